uavplan_add_test(test_coarse SOURCES macro_map_test.cpp q_learning_test.cpp exact_test.cpp lazy_exact_test.cpp sweep_test.cpp
                 mt64_test.cpp
                 coarse_test.cpp
                 LIBS uavplan::coarse)
# Fleets: CBS against a brute-force search over joint states (a few seconds).
uavplan_add_test(test_coarse_fleet SOURCES fleet_test.cpp LIBS uavplan::coarse)
# Three UAVs: the joint state space takes ~10 s a trial.
uavplan_add_test(test_coarse_fleet3 SOURCES fleet_test.cpp LIBS uavplan::coarse LABELS slow)
target_compile_definitions(test_coarse_fleet3 PRIVATE UAVPLAN_FLEET_THREE_UAVS=1)
uavplan_add_test(test_coarse_quality SOURCES quality_test.cpp LIBS uavplan::coarse LABELS slow)
