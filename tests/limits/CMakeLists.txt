# Limits of `sitfly reduce`: 10 million samples in one run, 200 runs, a run file
# over 1 GiB, each through the real binary with its peak memory checked. Label "limits":
# about a minute on the 2-core build machine and several GB of temporary files, so the
# sanitizer run (scripts/sanitize) should exclude it: ctest -LE limits.
add_executable(test_limits limits_test.cpp)
target_link_libraries(test_limits PRIVATE sitfly_common GTest::gtest GTest::gtest_main)
target_compile_definitions(test_limits PRIVATE SITFLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               SITFLY_BINARY_DIR="${PROJECT_BINARY_DIR}")
sitfly_apply_flags(test_limits)
add_dependencies(test_limits sitfly)
gtest_discover_tests(test_limits DISCOVERY_MODE PRE_TEST
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
  PROPERTIES ENVIRONMENT "SITFLY_EXE=$<TARGET_FILE:sitfly>" LABELS limits RUN_SERIAL TRUE
             TIMEOUT 600)
