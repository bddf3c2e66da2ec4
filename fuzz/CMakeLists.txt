# libFuzzer targets (configure with clang++ and -DSITFLY_BUILD_FUZZERS=ON; scripts/fuzz
# does it). Each target's crashing inputs are kept in fuzz/regressions/<target>/ and
# replayed by the normal test suite (tests/fuzz).
foreach(target fuzz_run_file fuzz_balance_toml fuzz_campaign_toml fuzz_model_json)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  sitfly_apply_flags(${target})
endforeach()
target_link_libraries(fuzz_run_file PRIVATE sitfly_campaign)
target_link_libraries(fuzz_balance_toml PRIVATE sitfly_campaign)
target_link_libraries(fuzz_campaign_toml PRIVATE sitfly_campaign)
target_link_libraries(fuzz_model_json PRIVATE sitfly_aero)
