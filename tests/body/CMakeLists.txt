sitfly_add_test(body
  SOURCES mass_properties_test.cpp rates_test.cpp pose_files_test.cpp
  DEPS sitfly_body)
