sitfly_add_test(pipeline SOURCES pipeline_test.cpp DEPS sitfly_pipeline)
