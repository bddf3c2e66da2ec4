# Uncertainty studies of a flight: Monte Carlo over the tunnel fit and the jumper's
# inputs, Sobol variance shares, sweeps over a grid of jumpers, their shards.
sitfly_add_stage(uncertainty
  SOURCES draws.cpp metrics.cpp shards.cpp jumper_inputs.cpp sobol.cpp montecarlo.cpp
    montecarlo_flight.cpp sweep.cpp outputs.cpp
  DEPS sitfly_validation sitfly_simulation sitfly_body sitfly_atmosphere sitfly_aero sitfly_common
    Threads::Threads)
