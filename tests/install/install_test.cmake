# Install.Package, run with cmake -P (tests/install/CMakeLists.txt passes the -D variables):
# 1. cmake --install BUILD_DIR --prefix WORK_DIR/prefix (a fresh prefix each run);
# 2. configure and build tests/install/consumer against it (CMAKE_PREFIX_PATH = the prefix only);
# 3. run its programs on MISSION, the installed CLI, and the installed Python package.
set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${prefix} ${consumer_build})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${what}:\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "Install.Package: ${what} failed (exit ${rc})")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# What the package must hold (a layer missing from the export would fail the consumer below).
foreach(f ${INCLUDEDIR}/uavplan/uavplan.hpp ${INCLUDEDIR}/uavplan/planner/planner.hpp
          ${INCLUDEDIR}/uavplan/coarse/exact.hpp ${CMAKEDIR}/uavplanConfig.cmake
          ${CMAKEDIR}/uavplanConfigVersion.cmake ${CMAKEDIR}/uavplanTargets.cmake
          ${BINDIR}/uavplan)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "Install.Package: ${prefix}/${f} was not installed")
  endif()
endforeach()
# detail/ headers only where a public header includes them: none of render's.
file(GLOB leaked ${prefix}/${INCLUDEDIR}/uavplan/render/detail/*)
if(leaked)
  message(FATAL_ERROR "Install.Package: private headers installed: ${leaked}")
endif()

set(launcher "")
if(CXX_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()
run("configure the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${consumer_build}
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher}
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CXX_FLAGS}"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run("build the consumer" ${CMAKE_COMMAND} --build ${consumer_build} -j2)

run("consumer" ${consumer_build}/consumer ${MISSION})
if(NOT run_output MATCHES "feasible plan, [0-9]+ macro moves, verify OK")
  message(FATAL_ERROR "Install.Package: unexpected consumer output")
endif()
run("consumer_coarse" ${consumer_build}/consumer_coarse)
run("installed CLI" ${prefix}/${BINDIR}/uavplan validate ${MISSION})

if(PYTHON_SITE)
  set(ENV{PYTHONPATH} ${prefix}/${PYTHON_SITE})
  set(ENV{PYTHONDONTWRITEBYTECODE} 1)
  run("installed Python package" ${PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_installed.py ${prefix}
      ${MISSION})
  if(NOT run_output MATCHES "feasible plan, [0-9]+ macro moves, verify OK")
    message(FATAL_ERROR "Install.Package: unexpected output of the installed Python package")
  endif()
endif()
