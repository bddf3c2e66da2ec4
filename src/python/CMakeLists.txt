# The Python module `sitfly` (pybind11): the package directory ${SITFLY_PYTHON_DIR}/sitfly
# holds the compiled core `_core` and the pure-Python __init__.py beside it, so that
# PYTHONPATH=${SITFLY_PYTHON_DIR} (scripts/python) makes `import sitfly` work. Built for
# Debian's interpreter /usr/bin/python3 (see the top-level CMakeLists.txt).
pybind11_add_module(sitfly_python MODULE
  module.cpp convert.cpp bind_common.cpp bind_reduction.cpp bind_aero.cpp bind_identification.cpp
  bind_body.cpp bind_jumplog.cpp bind_export.cpp bind_flight.cpp flight_args.cpp)
get_property(_stage_libs GLOBAL PROPERTY SITFLY_STAGE_LIBS)
target_link_libraries(sitfly_python PRIVATE ${_stage_libs})
target_include_directories(sitfly_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
sitfly_apply_flags(sitfly_python)
set_target_properties(sitfly_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${SITFLY_PYTHON_DIR}/sitfly)
# The static stage libraries go into a shared object: position-independent code (-fPIC
# instead of Debian's default -fPIE; the tests and the binary are unchanged). Without
# symbol interposition (the stages are not meant to be overridden at load time), -fPIC
# leaves the compiler free to inline as with -fPIE.
foreach(lib IN LISTS _stage_libs)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
  endif()
endforeach()
configure_file(sitfly/__init__.py ${SITFLY_PYTHON_DIR}/sitfly/__init__.py COPYONLY)
