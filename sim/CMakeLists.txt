# tactex::sim - the simulated world behind the robot interface: object and hole generation,
# the roller grasper in Simbody, the CVODE kinematic mode, the tactile sensor model and the
# ground-truth oracle.
tactex_add_folder_library(sim)
# SimTKmath exports its own, older SUNDIALS N_Vector functions (CPodes). With both shared
# libraries loaded, one of the two solvers binds the other's N_V* and crashes. So SUNDIALS is
# linked statically, ahead of Simbody, and its symbols stay out of the executable's dynamic
# table, so that each solver binds its own copy.
target_link_libraries(tactex_sim
  PUBLIC tactex::robot
  PRIVATE SUNDIALS::cvode_static SUNDIALS::nvecserial_static ${Simbody_LIBRARIES})
target_link_options(tactex_sim INTERFACE
  "LINKER:--exclude-libs,libsundials_cvode.a:libsundials_nvecserial.a")
target_include_directories(tactex_sim SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
