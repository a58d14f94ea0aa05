# The tactex command-line program.
add_executable(tactex
  main.cpp
  exec_command.cpp
  json_output.cpp
  cli_args.cpp
)
target_include_directories(tactex PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tactex PRIVATE tactex::executive)
