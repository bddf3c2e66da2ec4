#Export : CSV / JSON / JSBSim coefficient tables of an identified model.
sitfly_add_stage(export SOURCES export.cpp DEPS sitfly_aero)
