# Google Benchmark programs. Build Release (the default) before reading their numbers.
add_executable(tactex_executive_bench executive_bench.cpp)
target_link_libraries(tactex_executive_bench PRIVATE tactex::executive benchmark::benchmark)
