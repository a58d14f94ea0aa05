# tactex::geometry - the geometry every robot-side library shares: SO(3) and SE(3), triangle
# meshes and their files. Below robot, sim, estimation and control; depends on Eigen (and VTK
# inside its .cpp files for mesh files).
tactex_add_folder_library(geometry)
target_link_libraries(tactex_geometry PUBLIC Eigen3::Eigen)
