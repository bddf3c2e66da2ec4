#Export : CSV / JSON / JSBSim coefficient tables and the JSBSim aircraft of an identified model.
sitfly_add_stage(export SOURCES export.cpp jsbsim_aircraft.cpp jsbsim_flight.cpp
                 DEPS sitfly_aero sitfly_body sitfly_simulation)
