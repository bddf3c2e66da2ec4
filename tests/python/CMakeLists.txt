# The Python module's tests: pytest (Debian's python3-pytest) through the built module,
# one CTest test per test function (Python.<file>.<function>, label `python`), and the
# example notebook executed by jupyter nbconvert (Python.notebook, tests/python/
# run_notebook.py). Only when the module is built (SITFLY_BUILD_PYTHON).
if(NOT TARGET sitfly_python)
  return()
endif()
set(_python_env
  "PYTHONPATH=${SITFLY_PYTHON_DIR}"
  "SITFLY_EXE=$<TARGET_FILE:sitfly>"
  "SITFLY_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "MPLBACKEND=Agg"
  "PYTHONDONTWRITEBYTECODE=1")
file(GLOB _python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS _python_tests)
  get_filename_component(stem ${file} NAME_WE)
  file(STRINGS ${file} _defs REGEX "^def test_[A-Za-z0-9_]+\\(")
  foreach(def IN LISTS _defs)
    string(REGEX REPLACE "^def (test_[A-Za-z0-9_]+)\\(.*" "\\1" fn "${def}")
    add_test(NAME Python.${stem}.${fn}
             COMMAND ${SITFLY_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${file}::${fn}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(Python.${stem}.${fn} PROPERTIES ENVIRONMENT "${_python_env}"
                                                         LABELS python)
  endforeach()
endforeach()
add_test(NAME Python.notebook
         COMMAND ${SITFLY_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py
                 ${PROJECT_SOURCE_DIR}/examples/sitfly_tour.ipynb)
set_tests_properties(Python.notebook PROPERTIES ENVIRONMENT "${_python_env}" LABELS python)
