uavplan_add_test(test_mission_io
  SOURCES mission_io_test.cpp default_mission_test.cpp
  LIBS uavplan::mission uavplan::channel uavplan::geometry nlohmann_json::nlohmann_json)
uavplan_add_test(test_uav_model SOURCES uav_model_test.cpp LIBS uavplan::mission)
