# The Python module's dependencies (python/, docs/PYTHON.md): the system's
# Python 3 (Debian's /usr/bin/python3, not a pyenv or venv one first on PATH:
# the module is built for, installed into and tested with that interpreter),
# its NumPy, and pybind11 (Debian pybind11-dev). KNEERING_BUILD_PYTHON is ON
# when all are found.
set(KNEERING_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 the module is built for")
if(EXISTS ${KNEERING_PYTHON} AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE ${KNEERING_PYTHON})
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
find_package(pybind11 CONFIG QUIET)
set(_kneering_python_default OFF)
if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
  set(_kneering_python_default ON)
endif()
option(KNEERING_BUILD_PYTHON "Build the Python module kneering (pybind11)" ${_kneering_python_default})
if(KNEERING_BUILD_PYTHON AND NOT _kneering_python_default)
  message(FATAL_ERROR "KNEERING_BUILD_PYTHON needs python3-dev, python3-numpy and pybind11-dev "
                      "(scripts/install-deps.sh); found Python3 ${Python3_FOUND}, NumPy ${Python3_NumPy_FOUND}, "
                      "pybind11 ${pybind11_FOUND}")
endif()
