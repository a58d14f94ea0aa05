# tactex::robot - the robot boundary: the RollerGrasper interface, SensorFrame, the hole the
# robot is given, the work cell and its file, and the gripper's own kinematic description.
# Depends on tactex::geometry only.
tactex_add_folder_library(robot)
target_link_libraries(tactex_robot PUBLIC tactex::geometry)
