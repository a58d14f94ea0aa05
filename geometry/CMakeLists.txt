# tactex::geometry - the geometry every robot-side library shares: SO(3) and SE(3), triangle
# meshes, their primitives and files, and implicit surfaces. Below robot, sim, estimation and
# control; its public headers speak Eigen, and VTK stays inside its .cpp files.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOGeometry IOPLY)
tactex_add_folder_library(geometry)
target_link_libraries(tactex_geometry PUBLIC Eigen3::Eigen PRIVATE ${VTK_LIBRARIES})
