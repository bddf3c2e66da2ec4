sitfly_add_test(identification SOURCES fit_test.cpp selection_test.cpp identify_test.cpp bundled_truth_test.cpp
                io_test.cpp DEPS
                    sitfly_identification sitfly_synth sitfly_reduction)
