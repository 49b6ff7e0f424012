uavplan_add_test(test_channel SOURCES channel_test.cpp aerial_test.cpp antenna_test.cpp
                 coverage_probability_test.cpp LIBS uavplan::channel)
