# libFuzzer targets (configure with -DUAVPLAN_FUZZ=ON and CXX=clang++; scripts/fuzz-smoke.sh does).
# The fuzzer is built from the mission sources directly so that the reader itself carries the
# fuzzer's coverage instrumentation and ASan/UBSan, whatever the rest of the tree is built with.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "UAVPLAN_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

set(UAVPLAN_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                       -fno-omit-frame-pointer -g)

# Every source of uavplan_mission, taken from the target so that the list cannot fall behind.
get_target_property(uavplan_mission_sources uavplan_mission SOURCES)
list(TRANSFORM uavplan_mission_sources PREPEND ${PROJECT_SOURCE_DIR}/mission/)
add_executable(fuzz_mission_reader fuzz_mission_reader.cpp ${uavplan_mission_sources})
target_include_directories(fuzz_mission_reader PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_mission_reader PRIVATE ${UAVPLAN_FUZZ_FLAGS})
target_link_options(fuzz_mission_reader PRIVATE ${UAVPLAN_FUZZ_FLAGS})
# channel/geometry value types are header-only for what the reader uses except to_string etc.:
# link their libraries (uninstrumented is fine: the reader does not call into them).
target_link_libraries(fuzz_mission_reader PRIVATE uavplan::channel uavplan::geometry
                      nlohmann_json::nlohmann_json uavplan::geographiclib uavplan::libcsv
                      uavplan::warnings)

# The OpenCelliD station-file reader (mission/station_file.cpp), built the same way.
add_executable(fuzz_station_file fuzz_station_file.cpp ${uavplan_mission_sources})
target_include_directories(fuzz_station_file PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_station_file PRIVATE ${UAVPLAN_FUZZ_FLAGS})
target_link_options(fuzz_station_file PRIVATE ${UAVPLAN_FUZZ_FLAGS})
target_link_libraries(fuzz_station_file PRIVATE uavplan::channel uavplan::geometry
                      nlohmann_json::nlohmann_json uavplan::geographiclib uavplan::libcsv
                      uavplan::warnings)
