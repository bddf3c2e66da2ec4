# Tests of the sitfly binary as a whole: kill safety of its outputs.
sitfly_add_test(cli SOURCES kill_safety_test.cpp truncated_run_test.cpp DEPS sitfly_common)
add_dependencies(test_cli sitfly)
