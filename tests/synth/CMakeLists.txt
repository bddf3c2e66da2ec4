sitfly_add_test(synth
  SOURCES truth_test.cpp tunnel_test.cpp calibration_test.cpp spec_test.cpp
          campaign_test.cpp oracle.cpp roundtrip_test.cpp layout_forms_test.cpp repeatability_test.cpp
  DEPS sitfly_synth sitfly_reduction tomlplusplus::tomlplusplus)
