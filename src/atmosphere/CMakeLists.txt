sitfly_add_stage(atmosphere SOURCES atmosphere.cpp wind.cpp DEPS sitfly_common)
