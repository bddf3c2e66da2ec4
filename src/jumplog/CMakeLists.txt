# Real jump logs: FlySight reader, events, air data, output-error fit, round trip.
sitfly_add_stage(jumplog
  SOURCES reader.cpp utc_time.cpp smoother.cpp wind_circling.cpp phases.cpp wind_comparison.cpp air_data.cpp events.cpp fit.cpp attitude.cpp analysis.cpp
          output.cpp round_trip.cpp
  DEPS sitfly_atmosphere sitfly_common Ceres::ceres)
