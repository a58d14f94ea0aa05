# tactex::estimation - tactile frames to a point cloud (odometry, PCL ICP, loop closure, pose
# graph), the Gaussian-process shape belief, Monte-Carlo fit scores and acquisition.
file(GLOB estimation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT estimation_sources)
  message(STATUS "tactex_estimation: no sources yet, target skipped")
  return()
endif()
add_library(tactex_estimation ${estimation_sources})
add_library(tactex::estimation ALIAS tactex_estimation)
target_include_directories(tactex_estimation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(tactex_estimation
  PUBLIC tactex::robot
  PRIVATE ${PCL_LIBRARIES} PkgConfig::IPOPT)
target_include_directories(tactex_estimation SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(tactex_estimation PRIVATE ${PCL_DEFINITIONS})
