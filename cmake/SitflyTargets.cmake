# Helpers that give every sitfly target the same flags.
#
#   sitfly_add_stage(NAME SOURCES ... [DEPS ...])   -> static library sitfly_<NAME>
#   sitfly_add_test(NAME SOURCES ... [DEPS ...])    -> GoogleTest executable, registered with CTest
#   sitfly_add_bench(NAME SOURCES ... [DEPS ...])   -> Google Benchmark executable

set(SITFLY_WARNINGS -Wall -Wextra -Wpedantic)
if(SITFLY_WERROR)
  list(APPEND SITFLY_WARNINGS -Werror)
endif()

function(sitfly_apply_flags target)
  target_compile_options(${target} PRIVATE ${SITFLY_WARNINGS})
  if(SITFLY_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${SITFLY_SANITIZE} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${SITFLY_SANITIZE})
    # Eigen (Memory.h) switches to its own aligned malloc when __SANITIZE_ADDRESS__ is
    # defined, while the packaged Ceres was built with plain malloc/free. An Eigen
    # matrix allocated by one and freed by the other is an ASan bad-free (seen in
    # CovarianceImpl::GetCovarianceBlock...). glibc malloc on LP64 already aligns to
    # 16 bytes, Eigen's default alignment here, so say so and keep both sides equal.
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
  if(SITFLY_BUILD_FUZZERS)
    # coverage instrumentation for libFuzzer in every library the targets link
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

function(sitfly_add_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(sitfly_${name} STATIC ${ARG_SOURCES})
  target_include_directories(sitfly_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(sitfly_${name} PUBLIC ${ARG_DEPS})
  sitfly_apply_flags(sitfly_${name})
  if(SITFLY_SANITIZE)
    target_link_options(sitfly_${name} INTERFACE -fsanitize=${SITFLY_SANITIZE})
  endif()
  set_property(GLOBAL APPEND PROPERTY SITFLY_STAGE_LIBS sitfly_${name})
endfunction()

function(sitfly_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(test_${name} ${ARG_SOURCES})
  target_link_libraries(test_${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE
    SITFLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SITFLY_BINARY_DIR="${PROJECT_BINARY_DIR}")
  sitfly_apply_flags(test_${name})
  set(properties ENVIRONMENT "SITFLY_EXE=$<TARGET_FILE:sitfly>")
  if(SITFLY_SANITIZE)
    # Under the sanitizers the tests run several times slower; the pipeline's test flies
    # 6000 Monte Carlo draws with the body rate model (95 s in the normal build): each
    # test gets 30 min instead of ctest's --timeout (scripts/sanitize).
    list(APPEND properties TIMEOUT 1800)
  endif()
  gtest_discover_tests(test_${name} DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES ${properties})
endfunction()

function(sitfly_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(bench_${name} ${ARG_SOURCES})
  target_link_libraries(bench_${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE SITFLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  sitfly_apply_flags(bench_${name})
endfunction()
