sitfly_add_test(synth
  SOURCES truth_test.cpp tunnel_test.cpp calibration_test.cpp random_test.cpp spec_test.cpp
          campaign_test.cpp oracle.cpp roundtrip_test.cpp
  DEPS sitfly_synth tomlplusplus::tomlplusplus)
