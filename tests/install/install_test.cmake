# Install.Package, run with cmake -P (tests/install/CMakeLists.txt passes the -D variables):
# 1. cmake --install BUILD_DIR --prefix WORK_DIR/prefix (a fresh prefix each run);
# 2. configure and build tests/install/consumer against it (CMAKE_PREFIX_PATH = the prefix only);
# 3. run its programs on MISSION, the installed CLI, and the installed Python package.
cmake_minimum_required(VERSION 3.25)  # policies of a -P script (IN_LIST)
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
# detail/ headers only where an installed header includes them.
set(root ${prefix}/${INCLUDEDIR}/uavplan)
file(GLOB_RECURSE installed RELATIVE ${root} ${root}/*.hpp)
set(included "")
foreach(h IN LISTS installed)
  file(STRINGS ${root}/${h} lines REGEX "#[ \t]*include[ \t]*\"[a-z_0-9]+/detail/")
  foreach(line IN LISTS lines)
    if(line MATCHES "\"([^\"]+)\"")
      list(APPEND included ${CMAKE_MATCH_1})
    endif()
  endforeach()
endforeach()
foreach(h IN LISTS installed)
  if(h MATCHES "/detail/" AND NOT h IN_LIST included)
    message(FATAL_ERROR "Install.Package: ${h} is installed but no installed header includes it")
  endif()
endforeach()
if(NOT EXISTS ${root}/planner/planner.hpp OR EXISTS ${root}/render/detail/canvas.hpp)
  message(FATAL_ERROR "Install.Package: the public/private header split is wrong")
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
