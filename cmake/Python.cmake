# The Python module (python/, issue #15): built when pybind11 (Debian pybind11-dev, with
# python3-dev) is found; scripts/install-deps.sh installs both, so CI builds and tests it.
# The interpreter is /usr/bin/python3 unless told otherwise: the module is built for one Python
# ABI, and Debian's pybind11 and NumPy are packages of that interpreter.
option(UAVPLAN_PYTHON "Build the Python module in python/ when pybind11 is found" ON)
set(UAVPLAN_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH
    "Python interpreter the module is built for and tested with")
if(UAVPLAN_PYTHON AND UAVPLAN_SANITIZE)
  # An instrumented extension cannot load into an uninstrumented interpreter (the sanitizer
  # runtime must come first); the sanitizer build tests the C++ alone.
  message(STATUS "uavplan: no Python module in the sanitizer build")
elseif(UAVPLAN_PYTHON)
  set(Python_EXECUTABLE ${UAVPLAN_PYTHON_EXECUTABLE})
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    message(STATUS "uavplan: Python module for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
    add_subdirectory(python)
  else()
    message(STATUS "uavplan: no Python module (pybind11-dev and python3-dev not found)")
  endif()
endif()
