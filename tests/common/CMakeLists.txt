sitfly_add_test(common SOURCES common_test.cpp bisection_test.cpp sutherland_test.cpp student_t_test.cpp
                tunnel_axes_test.cpp random_test.cpp DEPS sitfly_common)
