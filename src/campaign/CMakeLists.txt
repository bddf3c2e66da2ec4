sitfly_add_stage(campaign
  SOURCES campaign.cpp run_reader.cpp
  DEPS sitfly_common tomlplusplus::tomlplusplus)
