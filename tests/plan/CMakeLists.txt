uavplan_add_test(test_plan_io SOURCES plan_io_test.cpp fleet_plan_io_test.cpp LIBS uavplan::plan)
# The fleet checks' building blocks on hand-computed cases (plan/detail/fleet_checks).
uavplan_add_test(test_plan_fleet_checks SOURCES fleet_checks_test.cpp fleet_verify_test.cpp
                 LIBS uavplan::plan)
# The verifier's tests may link channel/ and geometry/: they are the oracles its own model
# implementations are cross-checked against (the library itself links neither's functions).
uavplan_add_test(test_plan_verify SOURCES verify_test.cpp models_test.cpp radio_3gpp_test.cpp
                 LIBS uavplan::plan uavplan::channel uavplan::geometry uavplan::octomap)
# The verifier's station index against the scan (link_at, verify_plan with station_index off).
uavplan_add_test(test_plan_station_index SOURCES station_index_test.cpp LIBS uavplan::plan)
# A 16 km-scale plan (30 km of trajectory, stations, boxes, zones, OctoMap voxels): passes, one
# tamper is found, and the time verify takes is printed (no wall-clock assert).
uavplan_add_test(test_plan_verify_scale SOURCES verify_scale_test.cpp
                 LIBS uavplan::plan uavplan::channel uavplan::octomap LABELS slow)
