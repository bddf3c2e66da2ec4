sitfly_add_test(export SOURCES export_test.cpp jsbsim_aircraft_test.cpp DEPS sitfly_export)
