# tactex::estimation - tactile frames to a point cloud (odometry, PCL ICP, loop closure, pose
# graph), the Gaussian-process shape belief, Monte-Carlo fit scores and acquisition.
# The belief's dense Cholesky algebra calls LAPACK/BLAS (src/gp_lapack.hpp); Debian resolves
# liblapack.so.3 and libblas.so.3 to OpenBLAS at run time once libopenblas0-pthread is in.
find_package(LAPACK REQUIRED)
tactex_add_folder_library(estimation)
target_link_libraries(tactex_estimation
  PUBLIC tactex::robot
  PRIVATE ${PCL_LIBRARIES} PkgConfig::IPOPT LAPACK::LAPACK BLAS::BLAS
          ${CMAKE_DL_LIBS})  # dlsym finds OpenBLAS's thread setter (linear_algebra_threads.cpp)
target_include_directories(tactex_estimation SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(tactex_estimation PRIVATE ${PCL_DEFINITIONS})
# Vector exponentials and square roots for the kernels (see src/belief/kernel_values.cpp); this
# file only, so it cannot use the Eigen header the library shares precompiled without -ffast-math.
set_source_files_properties(src/belief/kernel_values.cpp PROPERTIES COMPILE_OPTIONS -ffast-math
                                                                         SKIP_PRECOMPILE_HEADERS ON)
