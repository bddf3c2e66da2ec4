configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.hpp @ONLY)
sitfly_add_stage(common
  SOURCES error.cpp atomic_write.cpp sha256.cpp csv_table.cpp json.cpp number_format.cpp text.cpp
          tunnel_axes.cpp student_t.cpp data_directory.cpp random.cpp
  DEPS Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto)
target_include_directories(sitfly_common PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Last-resort data directory (data_directory.hpp prefers SITFLY_DATA_DIR or data/ near the binary).
target_compile_definitions(sitfly_common PRIVATE SITFLY_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
