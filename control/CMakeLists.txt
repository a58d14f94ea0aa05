# tactex::control - roller-grasper kinematics and velocity control, Ipopt reorientation
# trajectories, surface-press pitch changes, OMPL approach planning, FCL clearance, insertion.
tactex_add_folder_library(control)
target_link_libraries(tactex_control
  PUBLIC tactex::estimation tactex::robot
  PRIVATE PkgConfig::IPOPT ${OMPL_LIBRARIES} fcl)
target_include_directories(tactex_control SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})

# Fixture meshes in the work cell file are read with VTK's STL and PLY readers.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOGeometry IOPLY)
target_link_libraries(tactex_control PRIVATE ${VTK_LIBRARIES})
