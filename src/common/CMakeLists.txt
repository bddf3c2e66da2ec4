configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.hpp @ONLY)
sitfly_add_stage(common
  SOURCES error.cpp atomic_write.cpp sha256.cpp csv_table.cpp number_format.cpp text.cpp tunnel_axes.cpp student_t.cpp autocorrelation.cpp
  DEPS Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto)
target_include_directories(sitfly_common PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
