uavplan_add_test(test_channel SOURCES channel_test.cpp LIBS uavplan::channel)
