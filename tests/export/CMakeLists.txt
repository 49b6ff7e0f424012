uavplan_add_test(test_export SOURCES export_test.cpp
                 LIBS uavplan::export uavplan::mission nlohmann_json::nlohmann_json)
