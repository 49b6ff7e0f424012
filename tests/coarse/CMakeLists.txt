uavplan_add_test(test_coarse SOURCES macro_map_test.cpp q_learning_test.cpp exact_test.cpp lazy_exact_test.cpp sweep_test.cpp
                 mt64_test.cpp
                 coarse_test.cpp
                 LIBS uavplan::coarse)
# Fleets: CBS against a brute-force search over joint states (a few seconds), one executable
# registered twice so that every test runs once: three UAVs (the joint state space takes ~10 s a
# trial) carry the slow label, the rest do not.
set(uavplan_fleet3 CoarseFleet.CbsMatchesBruteForceOnThreeUavsOf20x20)
uavplan_add_test(test_coarse_fleet SOURCES fleet_test.cpp LIBS uavplan::coarse
                 FILTER -${uavplan_fleet3})
gtest_discover_tests(test_coarse_fleet DISCOVERY_TIMEOUT 60 TEST_FILTER ${uavplan_fleet3}
                     PROPERTIES LABELS slow)
uavplan_add_test(test_coarse_quality SOURCES quality_test.cpp LIBS uavplan::coarse LABELS slow)
