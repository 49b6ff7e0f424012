uavplan_add_test(test_mission_io
  SOURCES mission_io_test.cpp default_mission_test.cpp
  LIBS uavplan::mission uavplan::channel uavplan::geometry nlohmann_json::nlohmann_json)
uavplan_add_test(test_geo SOURCES geo_test.cpp LIBS uavplan::mission)
uavplan_add_test(test_station_file SOURCES station_file_test.cpp LIBS uavplan::mission)
# 10^6 generated rows read in bounded memory (peak RSS growth is checked, not time).
uavplan_add_test(test_station_file_large SOURCES station_file_large_test.cpp
                 LIBS uavplan::mission LABELS slow)
