sitfly_add_bench(body SOURCES body_bench.cpp DEPS sitfly_body)
