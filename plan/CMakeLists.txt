# plan: Plan value types, the plan file (JSON, atomic write) and the independent verifier.
# Depends on mission/geometry value types only; OctoMap (to re-read the mission's map) and
# nlohmann-json are private. It must not link the planner layers (coarse, fine, planner).
add_library(uavplan_plan plan.cpp plan_io.cpp verify.cpp detail/bins.cpp detail/fleet_checks.cpp detail/fleet_verifier.cpp detail/models.cpp
  detail/octomap_obstacles.cpp detail/radio_3gpp.cpp detail/station_index.cpp detail/verifier.cpp detail/verify_route.cpp
  detail/verify_trajectory.cpp detail/verify_fleet.cpp)
add_library(uavplan::plan ALIAS uavplan_plan)
target_include_directories(uavplan_plan PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_plan PUBLIC uavplan::mission uavplan::geometry Eigen3::Eigen
                      PRIVATE nlohmann_json::nlohmann_json uavplan::octomap uavplan::warnings)
