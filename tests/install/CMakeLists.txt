# A project outside the tactex tree: it finds the installed package and links its targets the
# way an integrator's assembly workflow would. Built by install_and_build.cmake.
cmake_minimum_required(VERSION 3.22)
project(tactex_outside LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tactex REQUIRED)
message(STATUS "tactex ${tactex_VERSION} from ${tactex_DIR}")

# Every library the package promises is there under its exported name.
foreach(name IN ITEMS executive geometry robot sim estimation control evaluation)
  if(NOT TARGET tactex::${name})
    message(FATAL_ERROR "the installed tactex package has no target tactex::${name}")
  endif()
endforeach()

add_executable(embed_cell embed_cell.cpp)
# The program uses the executive and estimation; control and evaluation are linked as well so
# that every exported target's link interface (Ipopt, OMPL, FCL, Simbody, SUNDIALS) resolves.
target_link_libraries(embed_cell PRIVATE tactex::executive tactex::estimation tactex::control
                                         tactex::evaluation)
if(TARGET tactex::nodes)
  target_link_libraries(embed_cell PRIVATE tactex::nodes)
endif()
