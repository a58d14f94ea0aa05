# Google Benchmark programs. Build Release (the default) before reading their numbers.
add_executable(tactex_executive_bench executive_bench.cpp)
target_link_libraries(tactex_executive_bench PRIVATE tactex::executive benchmark::benchmark)

# Every other bench/<name>_bench.cpp is a program tactex_<name>_bench over the library it
# measures, listed here.
set(bench_libraries_belief tactex::estimation)
set(bench_libraries_geometry tactex::sim)
set(bench_libraries_mission tactex::evaluation)
set(bench_libraries_reconstruction tactex::estimation)
set(bench_libraries_sampling tactex::estimation)
set(bench_libraries_scoring tactex::estimation)
set(bench_libraries_simbody tactex::sim)
set(bench_libraries_tactile tactex::sim)
set(bench_libraries_trajectory tactex::control tactex::sim)
file(GLOB library_benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
list(REMOVE_ITEM library_benches ${CMAKE_CURRENT_SOURCE_DIR}/executive_bench.cpp)
foreach(source ${library_benches})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${stem})
  if(NOT DEFINED bench_libraries_${name})
    message(FATAL_ERROR "bench/${stem}.cpp: add set(bench_libraries_${name} ...) to ${CMAKE_CURRENT_LIST_FILE}")
  endif()
  add_executable(tactex_${stem} ${source})
  target_link_libraries(tactex_${stem} PRIVATE ${bench_libraries_${name}} benchmark::benchmark)
  target_compile_definitions(tactex_${stem} PRIVATE TACTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# Evaluation programs (they read ground truth through tactex::evaluation).
add_executable(tactex_lambda_sweep lambda_sweep.cpp)
target_link_libraries(tactex_lambda_sweep PRIVATE tactex::evaluation)
