# Example programs: a node of one's own used from XML, a node plugin, and (in a full build) an
# assembly cell that runs the insertion nodes once per part over the simulated grasper.
add_executable(tactex_example_custom_node custom_node.cpp)
target_link_libraries(tactex_example_custom_node PRIVATE tactex::executive)

add_library(tactex_example_gripper_plugin MODULE gripper_plugin.cpp)
target_link_libraries(tactex_example_gripper_plugin PRIVATE tactex::executive)

if(NOT TACTEX_EXECUTIVE_ONLY)
  add_executable(tactex_example_assembly_cell assembly_cell.cpp)
  target_link_libraries(tactex_example_assembly_cell PRIVATE tactex::nodes tactex::sim
                        tactex::estimation tactex::robot tactex::executive)
  target_compile_definitions(tactex_example_assembly_cell
                             PRIVATE TACTEX_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_executable(tactex_example_paper_mode_policies paper_mode_policies.cpp)
  target_link_libraries(tactex_example_paper_mode_policies PRIVATE tactex::evaluation)
endif()

if(TACTEX_BUILD_TESTS)
  add_test(NAME example.custom_node COMMAND tactex_example_custom_node)
  # 21 mm default hole and 20.5 mm set in the XML, 20 mm peg: the default and the literal both
  # reached the node.
  set_tests_properties(example.custom_node PROPERTIES LABELS examples PASS_REGULAR_EXPRESSION
                       "tree SUCCESS: clearance 1.0 mm in the default hole, 0.5 mm in the tight one")
  add_test(NAME example.plugin_through_cli
           COMMAND tactex exec ${CMAKE_CURRENT_SOURCE_DIR}/trees/plugin_grip.xml
                   --plugin $<TARGET_FILE:tactex_example_gripper_plugin>)
  set_tests_properties(example.plugin_through_cli PROPERTIES LABELS examples
                       PASS_REGULAR_EXPRESSION "\"status\":\"SUCCESS\".*\"width\":0.03")
  if(NOT TACTEX_EXECUTIVE_ONLY)
    # Every part runs to an outcome, in order, and the count closes the run. How many insert is
    # not asserted: the ideal-mode belief is over-confident, so some insertions miss (README).
    set(part_line "\\(canonical task [0-9]+, grasp [0-9]+\\): (inserted|not inserted) after [0-9]+ steps?, fit probability [0-9.]+ \\([^\n]+\\) \\| evaluation: true insertion error [0-9.]+ mm, (success|failure) \\| [0-9.]+ s\n")
    string(CONCAT cell_output "part A " "${part_line}" "part B " "${part_line}" "part C "
                  "${part_line}" "[0-3] of 3 parts inserted \\(evaluation: true insertion error "
                  "below [0-9.]+ mm\\)\\. The robot reported [0-3] inserted\\.")
    add_test(NAME example.assembly_cell COMMAND tactex_example_assembly_cell)
    set_tests_properties(example.assembly_cell PROPERTIES LABELS examples TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "${cell_output}")
    # One held-out task, one grasp, one policy: a mission line, then the tally that counts it.
    add_test(NAME example.paper_mode_policies
             COMMAND tactex_example_paper_mode_policies 1001 1 ucb)
    set_tests_properties(example.paper_mode_policies PROPERTIES LABELS examples
                         PASS_REGULAR_EXPRESSION
                         "task 1001 grasp 0 ucb: (success|failure) after ([1-9]|10) steps, best misses by [0-9.]+ mm
ucb: [01] of 1 succeed, mean steps")
  endif()
endif()
