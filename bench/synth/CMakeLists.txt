sitfly_add_bench(synth SOURCES synth_bench.cpp DEPS sitfly_synth)
