# Example programs: embedding the executive in an assembly cell, and a node plugin.
add_executable(tactex_example_assembly_cell assembly_cell.cpp)
target_link_libraries(tactex_example_assembly_cell PRIVATE tactex::executive)

add_library(tactex_example_gripper_plugin MODULE gripper_plugin.cpp)
target_link_libraries(tactex_example_gripper_plugin PRIVATE tactex::executive)

if(TACTEX_BUILD_TESTS)
  add_test(NAME example.assembly_cell COMMAND tactex_example_assembly_cell)
  set_tests_properties(example.assembly_cell PROPERTIES LABELS examples
                       PASS_REGULAR_EXPRESSION "3 of 3 parts inserted")
  add_test(NAME example.plugin_through_cli
           COMMAND tactex exec ${CMAKE_CURRENT_SOURCE_DIR}/trees/plugin_grip.xml
                   --plugin $<TARGET_FILE:tactex_example_gripper_plugin>)
  set_tests_properties(example.plugin_through_cli PROPERTIES LABELS examples
                       PASS_REGULAR_EXPRESSION "\"status\":\"SUCCESS\".*\"width\":0.03")
endif()
