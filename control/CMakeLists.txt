# tactex::control - roller-grasper kinematics and velocity control, Ipopt reorientation
# trajectories, surface-press pitch changes, OMPL approach planning, FCL clearance, insertion.
tactex_add_folder_library(control)
target_link_libraries(tactex_control
  PUBLIC tactex::robot
  PRIVATE PkgConfig::IPOPT ${OMPL_LIBRARIES} fcl)
target_include_directories(tactex_control SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
