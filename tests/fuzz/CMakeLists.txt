# Replays every fuzz seed and every kept crashing input through the fuzz targets, built
# here as ordinary test programs (no libFuzzer needed): a regression aborts the test.
foreach(target fuzz_run_file fuzz_balance_toml fuzz_campaign_toml fuzz_model_json)
  sitfly_add_test(${target}_replay
    SOURCES ${PROJECT_SOURCE_DIR}/fuzz/${target}.cpp replay_test.cpp
    DEPS sitfly_campaign sitfly_aero)
  target_include_directories(test_${target}_replay PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  target_compile_definitions(test_${target}_replay PRIVATE SITFLY_FUZZ_TARGET="${target}")
endforeach()
