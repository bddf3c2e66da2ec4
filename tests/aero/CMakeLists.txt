sitfly_add_test(aero SOURCES model_test.cpp model_json_test.cpp average_test.cpp full_scale_test.cpp lateral_test.cpp DEPS sitfly_aero)
