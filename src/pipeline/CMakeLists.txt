# reduce -> identify -> validate -> report in one go.
sitfly_add_stage(pipeline
  SOURCES pipeline.cpp
  DEPS sitfly_report sitfly_uncertainty sitfly_validation sitfly_identification sitfly_reduction sitfly_campaign)
