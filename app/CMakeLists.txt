# uavplan_app_cli: everything of the CLI but main(), so tests can call run_cli in-process.
# CLI11 is included by cli.cpp only (slow to compile).
add_library(uavplan_app_cli
  cli.cpp
  errors.cpp
  cmd_validate.cpp
  cmd_plan.cpp
  cmd_plan_fleet.cpp
  cmd_radio.cpp
  cmd_replan.cpp
  cmd_sweep.cpp
  cmd_merge.cpp
  sweep_run.cpp
  sweep_parts.cpp
  sha256.cpp
  cmd_export.cpp)
add_library(uavplan::app_cli ALIAS uavplan_app_cli)
target_include_directories(uavplan_app_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_app_cli
  PUBLIC uavplan::util uavplan::mission uavplan::channel uavplan::geometry
  PRIVATE uavplan::planner uavplan::plan uavplan::export uavplan::render uavplan::coarse uavplan::libcsv
          CLI11::CLI11 uavplan::warnings)

# `sweep --mpi`: the MPI code is one file, built only with UAVPLAN_MPI (the other one says so).
if(UAVPLAN_MPI)
  target_sources(uavplan_app_cli PRIVATE mpi_sweep.cpp)
  target_link_libraries(uavplan_app_cli PRIVATE MPI::MPI_CXX)
else()
  target_sources(uavplan_app_cli PRIVATE no_mpi_sweep.cpp)
endif()

add_executable(uavplan main.cpp)
target_link_libraries(uavplan PRIVATE uavplan::app_cli uavplan::warnings)
set_target_properties(uavplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
