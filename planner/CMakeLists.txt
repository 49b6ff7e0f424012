add_library(uavplan_planner coarse_adapter.cpp fleet.cpp incremental_world.cpp lazy_world.cpp
                            macro_costs.cpp planner.cpp refine.cpp replan.cpp replan_state.cpp
                            trajectory.cpp)
add_library(uavplan::planner ALIAS uavplan_planner)
target_include_directories(uavplan_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_planner PUBLIC uavplan::coarse uavplan::mission uavplan::plan
                      PRIVATE uavplan::util uavplan::fine uavplan::channel uavplan::geometry
                              uavplan::warnings)
