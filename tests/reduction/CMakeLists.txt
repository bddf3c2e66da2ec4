sitfly_add_test(reduction
  SOURCES steps_test.cpp sample_test.cpp statistics_test.cpp reduce_test.cpp cli_test.cpp
          layout_cli_test.cpp layout_test.cpp repeatability_test.cpp
  DEPS sitfly_reduction)
