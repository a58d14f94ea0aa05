# tactex::robot - the robot boundary: the RollerGrasper interface, SensorFrame, the hole the
# robot is given, and the gripper's own kinematic description. Depends on Eigen only.
tactex_add_folder_library(robot)
target_link_libraries(tactex_robot PUBLIC tactex::geometry)
