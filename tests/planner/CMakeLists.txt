uavplan_add_test(test_planner SOURCES planner_test.cpp land_recharge_test.cpp
                 LIBS uavplan::planner uavplan::plan uavplan::mission)
# The stages on their own: macro costs against the exact fine solver, conversions, stitching.
uavplan_add_test(test_planner_stages SOURCES macro_costs_test.cpp stages_test.cpp
                 LIBS uavplan::planner uavplan::fine uavplan::mission)
uavplan_add_test(test_planner_random SOURCES planner_random_test.cpp
                 LIBS uavplan::planner uavplan::plan uavplan::mission LABELS slow)
# Fleets: pads and separation of the plans checked by the test's own implementation.
uavplan_add_test(test_planner_fleet SOURCES fleet_test.cpp
                 LIBS uavplan::planner uavplan::plan uavplan::mission)
uavplan_add_test(test_replan SOURCES replan_test.cpp
                 LIBS uavplan::planner uavplan::plan uavplan::mission)

# Not a test: writes the studies' missions as files for scripts/plan-digests.sh.
add_executable(write_random_missions write_random_missions.cpp)
target_link_libraries(write_random_missions PRIVATE uavplan::mission uavplan::warnings)
target_include_directories(write_random_missions PRIVATE ${PROJECT_SOURCE_DIR})
# The lazy fine level and the lazy exact search against the eager planner.
uavplan_add_test(test_planner_lazy SOURCES lazy_test.cpp
                 LIBS uavplan::planner uavplan::fine uavplan::plan uavplan::mission)
# Incremental re-planning: touched cells, reused fine worlds, the saved state (small mission);
# the default mission's update (a few seconds of full builds: slow).
uavplan_add_test(test_incremental SOURCES incremental_test.cpp
                 LIBS uavplan::planner uavplan::plan uavplan::mission uavplan::fine)
uavplan_add_test(test_incremental_default SOURCES incremental_default_test.cpp
                 LIBS uavplan::planner uavplan::plan uavplan::mission uavplan::fine LABELS slow)
