sitfly_add_stage(body
  SOURCES segment_tables.cpp jumper.cpp pose_files.cpp body_json.cpp
  DEPS sitfly_common tomlplusplus::tomlplusplus)
