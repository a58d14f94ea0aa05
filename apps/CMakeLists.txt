# The tactex command-line program. The executive commands (exec, validate, nodes) always build;
# the simulator, reconstruction and scoring tools join them in a full build.
add_executable(tactex
  main.cpp
  exec_command.cpp
  json_output.cpp
  cli_args.cpp
)
target_include_directories(tactex PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tactex PRIVATE tactex::executive)

if(NOT TACTEX_EXECUTIVE_ONLY)
  add_subdirectory(figures)
  file(GLOB robot_tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
  target_sources(tactex PRIVATE ${robot_tool_sources})
  target_compile_definitions(tactex PRIVATE TACTEX_WITH_ROBOT_TOOLS=1)
  find_package(nlohmann_json 3 REQUIRED)
  target_link_libraries(tactex PRIVATE tactex::evaluation tactex::nodes tactex::estimation
                        tactex::sim tactex::robot tactex::geometry tactex::figures
                        nlohmann_json::nlohmann_json SQLite::SQLite3)
  # Where `tactex run` finds the shipped trees when run from the build tree.
  target_compile_definitions(tactex PRIVATE TACTEX_SOURCE_TREES="${PROJECT_SOURCE_DIR}/trees")
endif()
