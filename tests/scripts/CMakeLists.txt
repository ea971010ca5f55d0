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
# scripts/test's closing table: a stage over its share fails the run with the stage named; within
# their shares, the table passes; a stage with no share is named too.
file(WRITE ${SCRIPTS_OUT}/stages_over.txt "setup build 100\ntests 100000\n")
file(WRITE ${SCRIPTS_OUT}/stages_within.txt "setup build 100\ntests 100\n")
file(WRITE ${SCRIPTS_OUT}/stages_unknown.txt "setup build 100\nsurprise 5\n")
add_test(NAME scripts.stage_over_its_share_fails_named COMMAND ${CMAKE_SOURCE_DIR}/scripts/lib/stages ${SCRIPTS_OUT}/stages_over.txt)
set_tests_properties(scripts.stage_over_its_share_fails_named PROPERTIES WILL_FAIL TRUE)
add_test(NAME scripts.stage_over_its_share_names_it COMMAND ${CMAKE_SOURCE_DIR}/scripts/lib/stages ${SCRIPTS_OUT}/stages_over.txt)
set_tests_properties(scripts.stage_over_its_share_names_it PROPERTIES ENVIRONMENT RINGSIDE_STAGE_BUDGET=0
  PASS_REGULAR_EXPRESSION "tests +100000 s +of +360 s +OVER its share.*all +100100 s.*test: error: stage \"tests\" ran over its share")
add_test(NAME scripts.stages_within_their_shares_pass COMMAND ${CMAKE_SOURCE_DIR}/scripts/lib/stages ${SCRIPTS_OUT}/stages_within.txt)
set_tests_properties(scripts.stages_within_their_shares_pass PROPERTIES PASS_REGULAR_EXPRESSION "setup build +100 s +of +780 s")
add_test(NAME scripts.stage_without_a_share_fails COMMAND ${CMAKE_SOURCE_DIR}/scripts/lib/stages ${SCRIPTS_OUT}/stages_unknown.txt)
set_tests_properties(scripts.stage_without_a_share_fails PROPERTIES WILL_FAIL TRUE)
set_tests_properties(scripts.stage_over_its_share_fails_named scripts.stage_over_its_share_names_it
  scripts.stages_within_their_shares_pass scripts.stage_without_a_share_fails PROPERTIES LABELS scripts TIMEOUT 30)
ringside_finish_tests()
