uavplan_add_test(test_coarse SOURCES macro_map_test.cpp q_learning_test.cpp exact_test.cpp sweep_test.cpp
                 mt64_test.cpp
                 coarse_test.cpp
                 LIBS uavplan::coarse)
uavplan_add_test(test_coarse_quality SOURCES quality_test.cpp LIBS uavplan::coarse LABELS slow)
