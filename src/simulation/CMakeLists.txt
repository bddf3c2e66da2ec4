# The 6-DOF simulator. The adapter of identified models (identified_aero.cpp) needs the
# aero stage and, for the body's cross-flow model (body_crossflow.cpp) and the builder of
# an identified jumper's flight (flight_request.cpp: every command that flies one), the body; the
# core (dynamics, Earth models, integrators, events, scenario files, outputs) needs only
# body's mass_properties.hpp (header only) and the atmosphere; compressibility.cpp the
# drag rise with Mach over any AeroModel.
set(_sim_sources
    aero_loads.cpp
    check_case.cpp
    check_case_io.cpp
    compressibility.cpp
    dynamics.cpp
    earth.cpp
    euler_angles.cpp
    events.cpp
    flight_summary.cpp
    integrators.cpp
    output.cpp
    output_sampling.cpp
    simulate.cpp
    stepper.cpp
    trim.cpp)
set(_sim_deps sitfly_atmosphere sitfly_common)
if(TARGET sitfly_aero AND TARGET sitfly_body)
  list(APPEND _sim_sources identified_aero.cpp body_crossflow.cpp flight_request.cpp
                           flight_scenario.cpp)
  list(APPEND _sim_deps sitfly_aero sitfly_body)
endif()
sitfly_add_stage(simulation SOURCES ${_sim_sources} DEPS ${_sim_deps})
