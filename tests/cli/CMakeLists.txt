# Tests of the sitfly binary as a whole (they run SITFLY_EXE, set by ctest).
# test_cli: kill safety of its outputs and the truncated run file.
sitfly_add_test(cli SOURCES kill_safety_test.cpp truncated_run_test.cpp DEPS sitfly_common)
add_dependencies(test_cli sitfly)
# test_cli_contract: the bad-input matrix of README.md (exit status, message, what is
# written) for every subcommand, identify/export end to end, the matrix's own check, and
# the declared domain of every numeric option (option_domain_test.cpp), the progress
# reporter (progress_test.cpp, compiled with src/cli/progress.cpp).
sitfly_add_test(cli_contract
  SOURCES bad_input_test.cpp identify_export_test.cpp matrix_test.cpp option_domain_test.cpp
          scenario_cli_test.cpp envelope_cli_test.cpp first_hour_test.cpp progress_test.cpp
          ${PROJECT_SOURCE_DIR}/src/cli/progress.cpp
  DEPS sitfly_aero sitfly_common)
add_dependencies(test_cli_contract sitfly)
# The README's step-by-step walkthrough run as written, in fresh folders, twice, and with
# fewer outputs (tests/cli/walkthrough.sh says what it checks).
add_test(NAME Walkthrough.ReadmeStepByStepInFreshFolders
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/walkthrough.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:sitfly>)
