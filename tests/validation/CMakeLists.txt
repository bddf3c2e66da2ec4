sitfly_add_test(validation
  SOURCES quasi_steady_test.cpp bundled_test.cpp damping_test.cpp log_comparison_test.cpp
    log_round_trip_test.cpp log_circling_round_trip_test.cpp
  DEPS sitfly_validation)
# The flight options of every command that flies, through the binary.
sitfly_add_test(validation_cli SOURCES flight_options_cli_test.cpp DEPS sitfly_common)
add_dependencies(test_validation_cli sitfly)
