uavplan_add_test(test_mission_io
  SOURCES mission_io_test.cpp default_mission_test.cpp geo_mission_test.cpp fleet_mission_test.cpp
  LIBS uavplan::mission uavplan::channel uavplan::geometry nlohmann_json::nlohmann_json)
uavplan_add_test(test_geo SOURCES geo_test.cpp LIBS uavplan::mission)
uavplan_add_test(test_station_file SOURCES station_file_test.cpp LIBS uavplan::mission)
# 10^6 generated rows read in bounded memory (peak RSS growth is checked, not time).
uavplan_add_test(test_station_file_large SOURCES station_file_large_test.cpp
                 LIBS uavplan::mission LABELS slow)
# data/towers-example.csv is this generator's output (see its header comment).
add_executable(make_example_towers make_example_towers.cpp)
target_link_libraries(make_example_towers PRIVATE uavplan::mission uavplan::warnings)
target_include_directories(make_example_towers PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME Data.TowersExampleUpToDate
         COMMAND sh -c "\"$1\" \"$2\" > \"$3\" && \"$4\" -E compare_files \"$3\" \"$5\"" sh
                 $<TARGET_FILE:make_example_towers> ${PROJECT_SOURCE_DIR}/data/default.json
                 ${CMAKE_CURRENT_BINARY_DIR}/towers-example.csv ${CMAKE_COMMAND}
                 ${PROJECT_SOURCE_DIR}/data/towers-example.csv)
uavplan_add_test(test_uav_model SOURCES uav_model_test.cpp LIBS uavplan::mission)
# The update-file reader's bad inputs found by (or beyond the length limit of) its fuzzer.
uavplan_add_test(test_update SOURCES update_test.cpp LIBS uavplan::mission)
