sitfly_add_stage(reduction
  SOURCES calibration.cpp tares.cpp coefficients.cpp corrections.cpp air.cpp
          sample.cpp tare_lookup.cpp uncertainty.cpp statistics.cpp run_stream.cpp repeatability.cpp
          reduce.cpp
          writer.cpp
  DEPS sitfly_campaign)
