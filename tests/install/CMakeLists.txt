# Install.Package (issue #15): `cmake --install` of this build into a fresh prefix, then an
# outside project (tests/install/consumer) configured with find_package(uavplan), built against
# the installed headers and libraries and run on a mission; and the installed CLI and (when
# built) Python module run from the prefix. It installs from this build directory and never
# rebuilds the project: only the one-file consumer is compiled.
set(uavplan_python_site "")
if(TARGET uavplan_python)
  set(uavplan_python_site ${UAVPLAN_PYTHON_INSTALL_DIR})
endif()
# The sanitizer build's libraries need the sanitizer runtime at the consumer's link.
set(uavplan_consumer_flags "")
if(UAVPLAN_SANITIZE)
  set(uavplan_consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME Install.Package
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DMISSION=${CMAKE_CURRENT_SOURCE_DIR}/consumer/small-mission.json
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -DCXX_FLAGS=${uavplan_consumer_flags}
                 -DBINDIR=${CMAKE_INSTALL_BINDIR}
                 -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
                 -DCMAKEDIR=${UAVPLAN_INSTALL_CMAKEDIR}
                 -DPYTHON=${UAVPLAN_PYTHON_EXECUTABLE}
                 -DPYTHON_SITE=${uavplan_python_site}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(Install.Package PROPERTIES LABELS install TIMEOUT 300 RUN_SERIAL TRUE)
