# The 6-DOF simulator. The adapter of identified models (identified_aero.cpp) needs the
# aero stage; the core (dynamics, integrators, events, outputs) needs only body's
# mass_properties.hpp (header only) and the atmosphere.
set(_sim_sources aero_loads.cpp dynamics.cpp simulate.cpp output.cpp)
set(_sim_deps sitfly_atmosphere sitfly_common)
if(TARGET sitfly_aero)
  list(APPEND _sim_sources identified_aero.cpp)
  list(APPEND _sim_deps sitfly_aero)
endif()
sitfly_add_stage(simulation SOURCES ${_sim_sources} DEPS ${_sim_deps})
