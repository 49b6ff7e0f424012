# LeakSanitizer suppressions (fontconfig, OSMesa caches): the same file as the CLI tests'.
uavplan_add_test(test_render SOURCES render_test.cpp contour_test.cpp
                 ${PROJECT_SOURCE_DIR}/tests/app/lsan_suppressions.cpp
                 LIBS uavplan::render PkgConfig::CAIRO uavplan::octomap)
uavplan_add_test(test_render_fleet SOURCES fleet_render_test.cpp
                 ${PROJECT_SOURCE_DIR}/tests/app/lsan_suppressions.cpp LIBS uavplan::render PkgConfig::CAIRO)
