# One GoogleTest executable per library; ctest runs each test case on its own.
# GoogleTest's header (and Eigen's, PRECOMPILE) took a fifth of a test file's compile time and
# is precompiled once, or shared with the suite REUSE_PCH_FROM (same options and definitions).
# -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON compiles each file alone, which checks its includes.
# COST (seconds, default 1) is what ctest -j schedules by on a clone with no timing history yet:
# the costliest tests start first, so the few long missions do not end a run on one core.
function(tactex_add_test_suite name)
  cmake_parse_arguments(ARG "" "LABEL;REUSE_PCH_FROM;COST" "SOURCES;LIBS;PRECOMPILE" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 1)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  # Absolute paths: __FILE__ may be relative (compiler caches rewrite paths below their base).
  target_compile_definitions(${name} PRIVATE TACTEX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             TACTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(ARG_REUSE_PCH_FROM)
    tactex_precompile_headers(${name} REUSE_FROM ${ARG_REUSE_PCH_FROM})
  else()
    tactex_precompile_headers(${name} HEADERS <gtest/gtest.h> ${ARG_PRECOMPILE})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} COST ${ARG_COST} DISCOVERY_TIMEOUT 60)
endfunction()

tactex_add_test_suite(tactex_executive_tests LABEL executive
  SOURCES
    executive/value_test.cpp
    executive/blackboard_test.cpp
    executive/script_test.cpp
    executive/script_limits_test.cpp
    executive/sequence_fallback_test.cpp
    executive/parallel_test.cpp
    executive/conditional_controls_test.cpp
    executive/decorators_test.cpp
    executive/leaves_test.cpp
    executive/preconditions_test.cpp
    executive/ports_remapping_test.cpp
    executive/loader_errors_test.cpp
    executive/halting_test.cpp
    executive/async_actions_test.cpp
    executive/loggers_test.cpp
    executive/factory_test.cpp
  LIBS tactex::executive PkgConfig::TINYXML2 SQLite::SQLite3)

# The factory suite loads the example plugin through Factory::loadPlugin.
add_dependencies(tactex_executive_tests tactex_example_gripper_plugin)

# The robot-side and simulator libraries: one suite per component, each globbing its folder.
if(NOT TACTEX_EXECUTIVE_ONLY)
  # Every robot-side suite speaks Eigen: the first one precompiles GoogleTest and Eigen, the
  # others reuse that header (their options and definitions are the same).
  set(folder_suite_pch "")
  # tactex_add_folder_suite(name folder label [COST seconds] libraries...)
  function(tactex_add_folder_suite name folder label)
    cmake_parse_arguments(SUITE "" "COST" "" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
    if(sources)
      if(folder_suite_pch)
        set(pch REUSE_PCH_FROM ${folder_suite_pch})
      else()
        set(pch PRECOMPILE <Eigen/Core> <Eigen/Geometry>)
        set(folder_suite_pch ${name} PARENT_SCOPE)
      endif()
      tactex_add_test_suite(${name} LABEL ${label} COST ${SUITE_COST} SOURCES ${sources}
                            LIBS ${SUITE_UNPARSED_ARGUMENTS} ${pch})
      target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    endif()
  endfunction()
  tactex_add_folder_suite(tactex_geometry_tests geometry geometry tactex::geometry)
  tactex_add_folder_suite(tactex_robot_tests robot robot tactex::robot)
  tactex_add_folder_suite(tactex_sim_tests sim sim tactex::sim)
  tactex_add_folder_suite(tactex_simbody_tests simbody sim tactex::sim)
  tactex_add_folder_suite(tactex_reconstruction_tests reconstruction estimation
                          tactex::estimation tactex::sim)
  tactex_add_folder_suite(tactex_belief_tests belief estimation tactex::estimation)
  tactex_add_folder_suite(tactex_scoring_tests scoring estimation tactex::estimation)
  tactex_add_folder_suite(tactex_control_tests control control tactex::control tactex::estimation
                          tactex::sim)
  tactex_add_folder_suite(tactex_nodes_tests nodes nodes tactex::nodes tactex::evaluation)
  tactex_add_folder_suite(tactex_evaluation_tests evaluation evaluation tactex::evaluation COST 5)
  # Whole missions over the simulated grasper, 10-50 s each: started before everything else.
  tactex_add_folder_suite(tactex_mission_tests missions evaluation tactex::evaluation COST 60)
endif()

# The command-line tools' own pieces: the figures (read back with libpng; PLplot directly for
# the stream-handling checks).
if(NOT TACTEX_EXECUTIVE_ONLY)
  tactex_add_folder_suite(tactex_apps_tests apps apps tactex::figures PNG::PNG PkgConfig::PLPLOT)
endif()
if(NOT TACTEX_EXECUTIVE_ONLY)
  add_test(NAME apps.tools_chain
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/tools_chain_test.sh $<TARGET_FILE:tactex>)
  set_tests_properties(apps.tools_chain PROPERTIES LABELS apps TIMEOUT 600)
endif()

# Install the build into a fresh prefix and build an outside project against it with
# find_package(tactex REQUIRED) (tests/install/). It compiles and links a program: alone on the
# machine's cores (PROCESSORS), so ctest -j does not run heavy suites beside it.
if(NOT TACTEX_EXECUTIVE_ONLY)
  add_test(NAME install.find_package_outside
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_outside
                   -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                   -DBINDIR=${CMAKE_INSTALL_BINDIR} -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_build.cmake)
  set_tests_properties(install.find_package_outside PROPERTIES LABELS install TIMEOUT 900
                       PROCESSORS 2 COST 30)
endif()

# `tactex run` refuses bad input (files, trees, values) before anything moves.
if(NOT TACTEX_EXECUTIVE_ONLY)
  add_test(NAME apps.run_command
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/run_command_test.sh $<TARGET_FILE:tactex>)
  set_tests_properties(apps.run_command PROPERTIES LABELS apps TIMEOUT 300)
endif()

# `tactex evaluate reconstruction` refuses bad arguments by name, and a one-pair run writes its
# results, closures, summary and figure.
if(NOT TACTEX_EXECUTIVE_ONLY)
  add_test(NAME apps.evaluate_command
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/evaluate_command_test.sh $<TARGET_FILE:tactex>)
  set_tests_properties(apps.evaluate_command PROPERTIES LABELS apps TIMEOUT 300)
endif()

# `tactex evaluate belief` refuses bad arguments by name, and a one-task run writes its rows and
# summary.
if(NOT TACTEX_EXECUTIVE_ONLY)
  add_test(NAME apps.evaluate_belief
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/evaluate_belief_test.sh $<TARGET_FILE:tactex>)
  set_tests_properties(apps.evaluate_belief PROPERTIES LABELS apps TIMEOUT 900)
endif()

# `tactex campaign`: refusals, SIGKILL and resume, a killed worker, shards and merges, the report.
if(NOT TACTEX_EXECUTIVE_ONLY)
  add_test(NAME apps.campaign_command
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/campaign_command_test.sh $<TARGET_FILE:tactex>)
  set_tests_properties(apps.campaign_command PROPERTIES LABELS apps TIMEOUT 600 PROCESSORS 2 COST 30)
endif()

# The shipped Slurm scripts (scripts/slurm/) on a single-node Slurm the test starts and stops;
# skipped (exit 77) without root or without slurm-wlm and munge.
if(NOT TACTEX_EXECUTIVE_ONLY)
  add_test(NAME apps.slurm_campaign
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/slurm_campaign_test.sh $<TARGET_FILE:tactex>)
  set_tests_properties(apps.slurm_campaign PROPERTIES LABELS apps TIMEOUT 900 PROCESSORS 2
                       SKIP_RETURN_CODE 77 COST 30)
endif()

# The score map `tactex score` and `tactex run` share is program code (apps/tools/); its test in
# tests/apps/ compiles it in.
if(NOT TACTEX_EXECUTIVE_ONLY)
  target_sources(tactex_apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/tools/orientation_score_map.cpp)
  target_include_directories(tactex_apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/tools)
  target_link_libraries(tactex_apps_tests PRIVATE tactex::estimation)
endif()
