# The install-and-build-outside test (cmake -P): installs the build tree BUILD_DIR into a fresh
# prefix under WORK_DIR, configures and builds the outside project in this folder against it
# with find_package(tactex REQUIRED), and runs its program. Any failing step fails the test.
#   -DSOURCE_DIR=... -DBUILD_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCXX_COMPILER=...
#   -DLIBDIR=... -DBINDIR=... -DINCLUDEDIR=... (the build's CMAKE_INSTALL_<DIR>)
#   [-DLAUNCHER=ccache]
foreach(variable IN ITEMS SOURCE_DIR BUILD_DIR WORK_DIR GENERATOR CXX_COMPILER LIBDIR BINDIR
                          INCLUDEDIR)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "install_and_build.cmake: -D${variable}=... is required")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
set(outside_build ${WORK_DIR}/outside-build)
file(REMOVE_RECURSE ${WORK_DIR})

function(run_step what)
  message(STATUS "== ${what}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${what} failed (${result}): ${ARGN}")
  endif()
endfunction()

run_step("install into ${prefix}" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(installed IN ITEMS ${LIBDIR}/cmake/tactex/tactexConfig.cmake
                           ${LIBDIR}/cmake/tactex/tactexConfigVersion.cmake ${BINDIR}/tactex
                           ${INCLUDEDIR}/tactex/executive/factory.hpp)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "the install has no ${installed}")
  endif()
endforeach()
# Public headers only: each installed header is one of a library's include/ folder.
file(GLOB_RECURSE installed_headers RELATIVE ${prefix}/${INCLUDEDIR} ${prefix}/${INCLUDEDIR}/*)
foreach(header IN LISTS installed_headers)
  file(GLOB public ${SOURCE_DIR}/*/include/${header} ${SOURCE_DIR}/*/*/include/${header})
  if(NOT public)
    message(FATAL_ERROR "installed ${header} is not a public header of the source tree")
  endif()
endforeach()

set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
# Only the prefix is searched: no package registry, so the build tree cannot stand in for it.
run_step("configure the outside project"
         ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR} -B ${outside_build} -G ${GENERATOR}
         -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher}
         -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${outside_build}/CMakeCache.txt found_dir REGEX "^tactex_DIR:")
if(NOT found_dir STREQUAL "tactex_DIR:PATH=${prefix}/${LIBDIR}/cmake/tactex")
  message(FATAL_ERROR "find_package(tactex) did not use the install: ${found_dir}")
endif()
run_step("build the outside project" ${CMAKE_COMMAND} --build ${outside_build})
run_step("run the embedding program" ${outside_build}/embed_cell)
