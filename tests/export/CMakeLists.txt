uavplan_add_test(test_export SOURCES export_test.cpp
                 LIBS uavplan::export uavplan::mission nlohmann_json::nlohmann_json)
uavplan_add_test(test_export_octomap SOURCES octomap_export_test.cpp
                 LIBS uavplan::export uavplan::fine uavplan::octomap)
# MAVLink check of the exported legs with node-mavlink (tests/export/mavlink_check/): skipped
# (exit 77) when node/npm are missing or npm cannot install the pinned package. Label slow: it
# installs from the npm registry, once per build folder; the sanitizer build skips it.
add_executable(write_example_legs write_example_legs.cpp)
target_link_libraries(write_example_legs PRIVATE uavplan::export uavplan::warnings)
target_include_directories(write_example_legs PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME Export.MavlinkCheck
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_check/run_mavlink_check.sh
                 $<TARGET_FILE:write_example_legs> ${CMAKE_CURRENT_BINARY_DIR}/mavlink-check)
set_tests_properties(Export.MavlinkCheck PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS slow)
