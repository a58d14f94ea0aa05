# tactex::evaluation - EVALUATION code, the one library besides the tests that may read the
# simulator's ground truth: paper-mode missions (oracle sensing, true insertion error) for
# tuning and comparing exploration policies, simulated missions judged by the truth, campaigns
# of them (their SQLite database, workers and statistics), simulated rolls with their truth and
# the reconstruction evaluation against that truth (PCL's ICP and kd-tree, inside src/ only).
# The robot side never links it.
tactex_add_folder_library(evaluation)
target_link_libraries(tactex_evaluation PUBLIC tactex::estimation tactex::sim tactex::nodes
                      PRIVATE ${PCL_LIBRARIES} SQLite::SQLite3)
target_include_directories(tactex_evaluation SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(tactex_evaluation PRIVATE ${PCL_DEFINITIONS})
# Boost.Math's Student's t for the campaign's paired t-tests: header-only, used inside src/, so
# nothing of Boost reaches the installed package.
target_link_libraries(tactex_evaluation PRIVATE $<BUILD_INTERFACE:Boost::headers>)
