# The Python module `sitfly` (src/python/, pybind11), built for Debian's interpreter
# /usr/bin/python3: these machines may have another python3 first on PATH (pyenv) without
# numpy, so nothing here depends on PATH. SITFLY_BUILD_PYTHON is ON by default when
# pybind11, that interpreter's headers and numpy are found, OFF under the sanitizers and
# the fuzzers (an instrumented module does not load into an uninstrumented Python).
#
#   SITFLY_PYTHON_DIR  the directory to put on PYTHONPATH (scripts/python): it holds the
#                      package sitfly/ (__init__.py and the compiled _core)
set(SITFLY_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module")
set(SITFLY_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(Python3_EXECUTABLE ${SITFLY_PYTHON_EXECUTABLE})
set(_python_wanted ON)
if(SITFLY_SANITIZE OR SITFLY_BUILD_FUZZERS)
  set(_python_wanted OFF)
endif()
if(_python_wanted AND NOT (DEFINED CACHE{SITFLY_BUILD_PYTHON} AND NOT SITFLY_BUILD_PYTHON))
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
set(_python_found OFF)
if(_python_wanted AND Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
  set(_python_found ON)
endif()
if(DEFINED CACHE{SITFLY_BUILD_PYTHON} OR _python_found)
  option(SITFLY_BUILD_PYTHON "Build the Python module (pybind11-dev, python3-dev, python3-numpy)"
         ON)
else()
  # Not cached: a later configure with the packages installed builds the module.
  set(SITFLY_BUILD_PYTHON OFF)
  if(_python_wanted)
    message(STATUS "sitfly Python module not built: pybind11-dev, python3-dev or python3-numpy "
                   "missing for ${SITFLY_PYTHON_EXECUTABLE}")
  endif()
endif()
if(SITFLY_BUILD_PYTHON AND NOT _python_found)
  message(FATAL_ERROR "SITFLY_BUILD_PYTHON: pybind11, the headers or numpy of "
                      "${SITFLY_PYTHON_EXECUTABLE} not found (or a sanitizer/fuzzer build); "
                      "install pybind11-dev python3-dev python3-numpy or set it OFF")
endif()
if(SITFLY_BUILD_PYTHON)
  message(STATUS "sitfly Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}) in "
                 "${SITFLY_PYTHON_DIR}")
endif()
