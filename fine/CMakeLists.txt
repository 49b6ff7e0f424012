add_library(uavplan_fine free_space.cpp voxel_map.cpp fine_mdp.cpp fine_planner.cpp smoothing.cpp)
add_library(uavplan::fine ALIAS uavplan_fine)
target_include_directories(uavplan_fine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_fine PUBLIC uavplan::channel uavplan::geometry uavplan::mission
                      PRIVATE uavplan::util NLopt::nlopt uavplan::warnings)
