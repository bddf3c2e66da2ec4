sitfly_add_stage(reduction
  SOURCES steps.cpp statistics.cpp reduce.cpp writer.cpp
  DEPS sitfly_campaign)
