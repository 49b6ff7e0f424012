add_library(uavplan_mission mission.cpp mission_io.cpp update.cpp geo.cpp
            station_file.cpp)
add_library(uavplan::mission ALIAS uavplan_mission)
target_include_directories(uavplan_mission PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_mission PUBLIC uavplan::util uavplan::channel uavplan::geometry
                      PRIVATE nlohmann_json::nlohmann_json uavplan::geographiclib uavplan::libcsv
                              uavplan::warnings)
