# tactex::nodes - the insertion mission's behavior-tree nodes over estimation and control.
# They see the robot boundary only (robot::ObservedGrasper, robot::ObjectSensing, the work
# cell); nothing here links tactex::sim.
tactex_add_folder_library(nodes)
target_link_libraries(tactex_nodes PUBLIC tactex::executive tactex::estimation tactex::control)
