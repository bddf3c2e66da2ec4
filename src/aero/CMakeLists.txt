#The identified coefficient model : bases(structure_eval.hpp), evaluation, JSON file.
sitfly_add_stage(aero SOURCES model.cpp model_draw.cpp model_json.cpp table.cpp full_scale.cpp lateral.cpp DEPS sitfly_common)
