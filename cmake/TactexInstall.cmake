# Install rules and the exported CMake package, so that a project outside this tree can
#   find_package(tactex REQUIRED)
#   target_link_libraries(app PRIVATE tactex::executive tactex::control)
# Installed: the libraries that exist in this build (each as tactex::<name>), their public
# headers (the include/ folder of each), the tactex program, tactexConfig.cmake with its
# version file, and the exported targets. Not installed: tests, benchmarks, examples, and the
# figures library, which only the tactex program uses.
#
# The libraries are static, so a consumer links their private dependencies too (PCL, Ipopt,
# OMPL, Simbody, ...); tactexConfig.cmake finds each of them with find_dependency.
include_guard(GLOBAL)
include(CMakePackageConfigHelpers)

# Every library an integrator may link, in dependency order. tactex::nodes is installed once
# its folder is part of the build.
set(TACTEX_INSTALLABLE_LIBRARIES geometry executive robot sim estimation control evaluation nodes)

# Call once, after every add_subdirectory of a library.
function(tactex_install)
  set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/tactex)
  set(installed "")
  foreach(name IN LISTS TACTEX_INSTALLABLE_LIBRARIES)
    if(NOT TARGET tactex_${name})
      continue()
    endif()
    set_target_properties(tactex_${name} PROPERTIES EXPORT_NAME ${name})
    install(TARGETS tactex_${name} EXPORT tactexTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
            RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    # The public headers are what include/ holds; src/ keeps the private ones.
    get_target_property(folder tactex_${name} SOURCE_DIR)
    install(DIRECTORY ${folder}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
            FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
    list(APPEND installed ${name})
  endforeach()

  if(TARGET tactex)
    install(TARGETS tactex RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    # `tactex run` looks for the shipped trees in <prefix>/share/tactex/trees.
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/trees/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tactex/trees)
  endif()

  install(EXPORT tactexTargets NAMESPACE tactex:: DESTINATION ${package_dir}
          FILE tactexTargets.cmake)

  # What the config file must find: the executive's dependencies always, the robot side's when
  # the robot-side libraries are part of this build (not in a TACTEX_EXECUTIVE_ONLY build).
  if("robot" IN_LIST installed)
    set(TACTEX_WITH_ROBOT_LIBRARIES TRUE)
  else()
    set(TACTEX_WITH_ROBOT_LIBRARIES FALSE)
  endif()
  string(REPLACE ";" " " TACTEX_INSTALLED_LIBRARIES "${installed}")
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tactexConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/cmake/tactexConfig.cmake
                                INSTALL_DESTINATION ${package_dir})
  # Before 1.0 a minor version may change the API: only the same major.minor is compatible.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/tactexConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/cmake/tactexConfig.cmake
                ${PROJECT_BINARY_DIR}/cmake/tactexConfigVersion.cmake
          DESTINATION ${package_dir})
endfunction()
