uavplan_add_test(test_app_validate
  SOURCES validate_errors_test.cpp validate_summary_test.cpp
  LIBS uavplan::app_cli uavplan::mission nlohmann_json::nlohmann_json)
uavplan_add_test(test_app_plan SOURCES plan_cli_test.cpp
  LIBS uavplan::app_cli uavplan::mission uavplan::plan nlohmann_json::nlohmann_json)
uavplan_add_test(test_app_radio SOURCES radio_cli_test.cpp
  LIBS uavplan::app_cli uavplan::mission nlohmann_json::nlohmann_json)
