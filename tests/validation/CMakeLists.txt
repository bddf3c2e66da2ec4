sitfly_add_test(validation
  SOURCES quasi_steady_test.cpp montecarlo_test.cpp jumper_inputs_test.cpp montecarlo_flight_test.cpp
    bundled_test.cpp damping_test.cpp log_comparison_test.cpp log_round_trip_test.cpp
    log_circling_round_trip_test.cpp
  DEPS sitfly_validation)
# scripts/shard through GNU parallel: sharded Monte Carlo and sweep merge to the
# unsharded bytes (needs the sitfly binary and `parallel`, installed by scripts/setup).
add_test(NAME ShardThroughGnuParallel
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shard_test.sh $<TARGET_FILE:sitfly> ${PROJECT_SOURCE_DIR})
# The Monte Carlo and sweep options through the binary.
sitfly_add_test(validation_cli SOURCES montecarlo_cli_test.cpp flight_options_cli_test.cpp
  montecarlo_reference_test.cpp
  DEPS sitfly_common)
add_dependencies(test_validation_cli sitfly)
# The report's Monte Carlo section and the sweep figure.
sitfly_add_test(validation_report SOURCES montecarlo_report_test.cpp DEPS sitfly_report)
