# python — the `uavplan` Python package (issue #15; docs/python.md): uavplan/__init__.py over the
# extension module uavplan._core (pybind11, module.cpp + coarse_env.cpp). Included by
# cmake/Python.cmake when pybind11 and the Python headers are found.
#
# In the build tree the package is ${PROJECT_BINARY_DIR}/python/uavplan (PYTHONPATH=build/python);
# `cmake --install` puts it in the prefix's site directory (UAVPLAN_PYTHON_INSTALL_DIR).

# A Python extension is a shared object: every static library it links must be position
# independent (this only adds -fPIC to their objects; the CLI and its outputs are unchanged).
foreach(t IN LISTS uavplan_export_targets)
  get_target_property(type ${t} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

set(uavplan_python_dir ${PROJECT_BINARY_DIR}/python/uavplan)
# NO_EXTRAS: no LTO (the static libraries are not LTO objects; it would only slow the link).
pybind11_add_module(uavplan_python MODULE NO_EXTRAS module.cpp coarse_env.cpp)
set_target_properties(uavplan_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${uavplan_python_dir})
target_include_directories(uavplan_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_python PRIVATE uavplan::uavplan uavplan::planner uavplan::coarse
                      uavplan::plan uavplan::mission uavplan::geometry uavplan::render
                      uavplan::warnings)
# The pure-Python part, copied next to the extension (configure_file re-runs on changes).
configure_file(uavplan/__init__.py ${uavplan_python_dir}/__init__.py COPYONLY)

# The site directory under the install prefix, e.g. lib/python3.11/site-packages.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '.', 'base': '.'}))"
  OUTPUT_VARIABLE uavplan_site OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REGEX REPLACE "^\\./" "" uavplan_site "${uavplan_site}")
set(UAVPLAN_PYTHON_INSTALL_DIR "${uavplan_site}" CACHE STRING
    "Where the Python package goes, relative to the install prefix")
install(TARGETS uavplan_python LIBRARY DESTINATION ${UAVPLAN_PYTHON_INSTALL_DIR}/uavplan)
install(FILES uavplan/__init__.py DESTINATION ${UAVPLAN_PYTHON_INSTALL_DIR}/uavplan)

if(PROJECT_IS_TOP_LEVEL AND BUILD_TESTING)
  # Plain unittest with the interpreter the module was built for; one ctest entry per file.
  foreach(name api plan_json coarse_env example)
    add_test(NAME Python.${name}
             COMMAND ${Python_EXECUTABLE} -m unittest -v test_${name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(Python.${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;UAVPLAN_CLI=$<TARGET_FILE:uavplan>;UAVPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
