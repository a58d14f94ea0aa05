# libFuzzer targets for the two parsers that read user text. Configure with clang and
# -DTACTEX_FUZZ=ON -DTACTEX_EXECUTIVE_ONLY=ON (scripts/fuzz.sh does).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TACTEX_FUZZ needs clang (CXX=clang++)")
endif()
foreach(target fuzz_xml_loader fuzz_script_parser)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE tactex::executive)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
