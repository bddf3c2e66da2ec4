set(_sim_tests check_case_test.cpp dynamics_test.cpp earth_test.cpp limbs_test.cpp
               rigid_body_reference_test.cpp simulate_test.cpp compressibility_test.cpp)
set(_sim_test_deps sitfly_simulation)
if(TARGET sitfly_aero AND TARGET sitfly_body)
  list(APPEND _sim_tests identified_aero_test.cpp body_crossflow_test.cpp body_aero_test.cpp
       crossflow_closed_form_test.cpp)
endif()
if(TARGET sitfly_body)
  list(APPEND _sim_tests body_limbs_test.cpp)
  list(APPEND _sim_test_deps sitfly_body)
endif()
sitfly_add_test(simulation SOURCES ${_sim_tests} DEPS ${_sim_test_deps})
