sitfly_add_bench(reduction SOURCES reduction_bench.cpp DEPS sitfly_reduction)
