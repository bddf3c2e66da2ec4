sitfly_add_test(identification
  SOURCES fit_test.cpp
  DEPS sitfly_identification)
