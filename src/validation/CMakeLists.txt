# Quasi-steady prediction vs 6-DOF, stability of the steady fall, Monte Carlo, the
# tunnel model against a jump log.
sitfly_add_stage(validation
  SOURCES quasi_steady.cpp stability.cpp montecarlo.cpp montecarlo_flight.cpp jumper_inputs.cpp sobol.cpp sweep.cpp
    validate.cpp validate_io.cpp log_comparison.cpp log_files.cpp
  DEPS sitfly_simulation sitfly_jumplog sitfly_body sitfly_atmosphere sitfly_aero sitfly_common Threads::Threads)
