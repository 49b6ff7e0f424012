uavplan_add_test(test_app_validate
  SOURCES validate_errors_test.cpp validate_summary_test.cpp lsan_suppressions.cpp
  LIBS uavplan::app_cli uavplan::mission nlohmann_json::nlohmann_json)
uavplan_add_test(test_app_plan SOURCES plan_cli_test.cpp lsan_suppressions.cpp
  LIBS uavplan::app_cli uavplan::mission uavplan::plan nlohmann_json::nlohmann_json)
uavplan_add_test(test_app_radio SOURCES radio_cli_test.cpp lsan_suppressions.cpp
  LIBS uavplan::app_cli uavplan::mission nlohmann_json::nlohmann_json)
uavplan_add_test(test_app_sweep SOURCES sweep_cli_test.cpp lsan_suppressions.cpp
  LIBS uavplan::app_cli)
target_compile_definitions(test_app_sweep PRIVATE UAVPLAN_MPI_BUILT=$<BOOL:${UAVPLAN_MPI}>)

# `mpirun -np 2 uavplan sweep --mpi` writes the single process's sweep.csv, byte for byte, and
# bad input ends every rank with exit 2 and one message (a few seconds).
if(UAVPLAN_MPI)
  add_test(NAME SweepCli.MpiMatchesSingleProcess
           COMMAND ${CMAKE_COMMAND} -DUAVPLAN=$<TARGET_FILE:uavplan> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep_test
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep_test.cmake)
  # OpenMPI keeps process-lifetime allocations that LeakSanitizer would report (UAVPLAN_SANITIZE).
  set_tests_properties(SweepCli.MpiMatchesSingleProcess
                       PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 120)
endif()
uavplan_add_test(test_app_geo SOURCES geo_cli_test.cpp lsan_suppressions.cpp
  LIBS uavplan::app_cli uavplan::mission nlohmann_json::nlohmann_json)
# verify and render on the hand-computed fleet fixtures (tests/app/fixtures/fleet).
uavplan_add_test(test_app_fleet SOURCES fleet_cli_test.cpp lsan_suppressions.cpp
  LIBS uavplan::app_cli)
