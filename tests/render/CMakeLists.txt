uavplan_add_test(test_render SOURCES render_test.cpp contour_test.cpp LIBS uavplan::render PkgConfig::CAIRO uavplan::octomap)
uavplan_add_test(test_render_fleet SOURCES fleet_render_test.cpp LIBS uavplan::render PkgConfig::CAIRO)
