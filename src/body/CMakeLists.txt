sitfly_add_stage(body
  SOURCES segment_tables.cpp jumper.cpp pose_files.cpp body_json.cpp
  DEPS sitfly_common tomlplusplus::tomlplusplus)
# Last-resort pose directory (the CLI prefers SITFLY_DATA_DIR or data/poses near the binary).
target_compile_definitions(sitfly_body PRIVATE
  SITFLY_BODY_SOURCE_POSE_DIR="${PROJECT_SOURCE_DIR}/data/poses")
