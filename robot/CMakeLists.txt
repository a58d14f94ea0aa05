# tactex::robot - the robot boundary: the RollerGrasper interface, SensorFrame, the hole the
# robot is given, and the gripper's own kinematic description. Depends on Eigen only.
file(GLOB robot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tactex_robot ${robot_sources})
add_library(tactex::robot ALIAS tactex_robot)
target_include_directories(tactex_robot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(tactex_robot PUBLIC Eigen3::Eigen)
