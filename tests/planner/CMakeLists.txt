uavplan_add_test(test_planner SOURCES planner_test.cpp
                 LIBS uavplan::planner uavplan::plan uavplan::mission)
uavplan_add_test(test_planner_random SOURCES planner_random_test.cpp
                 LIBS uavplan::planner uavplan::plan uavplan::mission LABELS slow)
uavplan_add_test(test_replan SOURCES replan_test.cpp
                 LIBS uavplan::planner uavplan::plan uavplan::mission)
