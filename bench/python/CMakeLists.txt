# The C++ side of the Python module's call overhead (python_overhead.py compares).
sitfly_add_bench(python_overhead SOURCES python_overhead_bench.cpp
                 DEPS sitfly_simulation sitfly_aero)
