cmake_minimum_required(VERSION 3.22)
project(tactex VERSION 0.1.0 LANGUAGES C CXX)

# ---- options ---------------------------------------------------------------------------------
option(TACTEX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TACTEX_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(TACTEX_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TACTEX_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TACTEX_EXECUTIVE_ONLY "Build only the executive and its tests (sanitizer/fuzz builds)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)

# ---- build speed -----------------------------------------------------------------------------
# A compiler cache makes rebuilds after a checkout or a configuration change cheap.
find_program(TACTEX_CCACHE ccache)
if(TACTEX_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${TACTEX_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${TACTEX_CCACHE})
endif()

# Precompiles HEADERS for TARGET, or reuses the header precompiled for REUSE_FROM (a target with
# the same compile options and definitions). ccache caches such compiles only when told that
# the header's macros and __TIME__ cannot change an object (its "sloppiness"), so the
# target's compiles pass that through its environment.
function(tactex_precompile_headers target)
  cmake_parse_arguments(ARG "" "REUSE_FROM" "HEADERS" ${ARGN})
  if(ARG_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${ARG_REUSE_FROM})
  else()
    target_precompile_headers(${target} PRIVATE ${ARG_HEADERS})
  endif()
  if(TACTEX_CCACHE AND CMAKE_CXX_COMPILER_LAUNCHER STREQUAL TACTEX_CCACHE
     AND NOT CMAKE_DISABLE_PRECOMPILE_HEADERS)
    set_property(TARGET ${target} PROPERTY CXX_COMPILER_LAUNCHER
                 ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros ${TACTEX_CCACHE})
  endif()
endfunction()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
                    -Wcast-align -Woverloaded-virtual -Wnull-dereference)

if(TACTEX_FUZZ)
  # Everything is instrumented for coverage and checked by ASan/UBSan; the fuzz targets add
  # libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TACTEX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies ----------------------------------------------------------------------------
# Every library the project uses is found here, once; the folders link the targets they need.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

if(NOT TACTEX_EXECUTIVE_ONLY)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Simbody REQUIRED)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
  # Ipopt's headers need HAVE_CSTDDEF to pick <cstddef> over <stddef.h>.
  set_property(TARGET PkgConfig::IPOPT APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS HAVE_CSTDDEF)
  find_package(ompl REQUIRED)
  find_package(fcl REQUIRED)
  find_package(PCL REQUIRED COMPONENTS common io kdtree registration filters features)
  find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial)
  find_package(PNG REQUIRED)
  # Figures with axes, legends and colour bars: PLplot's C API, drawing through pngcairo.
  pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
endif()

if(TACTEX_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()
if(TACTEX_BUILD_BENCHMARKS AND NOT TACTEX_EXECUTIVE_ONLY)
  find_package(benchmark REQUIRED)
endif()

# ---- targets: one library per folder ---------------------------------------------------------
# A robot-side library: every src/*.cpp of the calling folder, its include/ as the public
# headers, target tactex_<name> with alias tactex::<name>.
function(tactex_add_folder_library name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(tactex_${name} ${sources})
  add_library(tactex::${name} ALIAS tactex_${name})
  target_include_directories(tactex_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  tactex_precompile_headers(tactex_${name} REUSE_FROM tactex_eigen_pch)
endfunction()

add_subdirectory(executive)
if(NOT TACTEX_EXECUTIVE_ONLY)
  # Eigen, which every robot-side library's public headers use, precompiled once with no
  # definition of its own so that each library (with its own definitions) can reuse it.
  file(WRITE ${PROJECT_BINARY_DIR}/eigen_pch.cpp "")
  add_library(tactex_eigen_pch OBJECT ${PROJECT_BINARY_DIR}/eigen_pch.cpp)
  target_link_libraries(tactex_eigen_pch PRIVATE Eigen3::Eigen)
  tactex_precompile_headers(tactex_eigen_pch HEADERS <Eigen/Core> <Eigen/Geometry>)
  add_subdirectory(geometry)
  add_subdirectory(robot)
  add_subdirectory(sim)
  add_subdirectory(estimation)
  add_subdirectory(control)
  add_subdirectory(nodes)
  add_subdirectory(evaluation)
endif()
add_subdirectory(apps)
if(TACTEX_FUZZ)
  add_subdirectory(fuzz)
endif()
if(TACTEX_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TACTEX_BUILD_BENCHMARKS AND NOT TACTEX_EXECUTIVE_ONLY)
  add_subdirectory(bench)
endif()
add_subdirectory(examples)

# Install rules and the exported package tactexConfig.cmake (cmake/TactexInstall.cmake), last:
# they install every library target defined above.
include(TactexInstall)
tactex_install()
