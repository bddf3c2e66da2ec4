sitfly_add_test(uncertainty
  SOURCES montecarlo_test.cpp jumper_inputs_test.cpp montecarlo_flight_test.cpp bundled_test.cpp
  DEPS sitfly_uncertainty)
# scripts/shard through GNU parallel: sharded Monte Carlo and sweep merge to the
# unsharded bytes (needs the sitfly binary and `parallel`, installed by scripts/setup).
add_test(NAME ShardThroughGnuParallel
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shard_test.sh $<TARGET_FILE:sitfly> ${PROJECT_SOURCE_DIR})
# The Monte Carlo and sweep options through the binary.
sitfly_add_test(uncertainty_cli SOURCES montecarlo_cli_test.cpp montecarlo_reference_test.cpp
  DEPS sitfly_common)
add_dependencies(test_uncertainty_cli sitfly)
# The report's Monte Carlo section and the sweep figure.
sitfly_add_test(uncertainty_report SOURCES montecarlo_report_test.cpp DEPS sitfly_report)
