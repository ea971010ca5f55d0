# The README's two commands themselves: what setup installs for whom, how a failed step reads, and
# the main job's closing lines (label scripts).
# Outside RINGSIDE_TEST_OUT: the main job's listing is tested on stand-in .glb files (zeros), which
# the validator test (over every .glb in RINGSIDE_TEST_OUT) must not see.
set(SCRIPTS_OUT ${CMAKE_BINARY_DIR}/scripts_test_out)
add_test(NAME scripts.main_job_setup_needs_no_test_tools
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup_steps.sh main-needs-no-test-tools)
add_test(NAME scripts.npm_unreachable_names_the_step
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup_steps.sh npm-unreachable ${SCRIPTS_OUT}/npm)
add_test(NAME scripts.main_job_lists_what_it_made
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/list_made.sh ${SCRIPTS_OUT}/list_made)
set_tests_properties(scripts.main_job_setup_needs_no_test_tools scripts.npm_unreachable_names_the_step
  scripts.main_job_lists_what_it_made PROPERTIES LABELS scripts TIMEOUT 120)
# scripts/code-figures (issue 21's before/after figures) over a fixture tree and a tiny CMake project.
add_test(NAME scripts.code_figures_measures_a_fixture
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/code_figures.sh ${SCRIPTS_OUT}/code_figures)
set_tests_properties(scripts.code_figures_measures_a_fixture PROPERTIES LABELS scripts TIMEOUT 60)
ringside_finish_tests()
