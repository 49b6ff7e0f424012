uavplan_add_test(test_geometry SOURCES grid_test.cpp shapes_test.cpp world_test.cpp
                 LIBS uavplan::geometry)
