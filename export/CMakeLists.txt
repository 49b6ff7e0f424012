# export: QGroundControl legs and GeoJSON from a mission and a plan (docs/export.md). Depends on
# mission (the geo frame), plan and geometry value types, and fine for the voxel maps of the
# OctoMap export (the same maps the planner searches); never on the planner layers.
add_library(uavplan_export common.cpp qgc.cpp geojson.cpp octomap.cpp)
add_library(uavplan::export ALIAS uavplan_export)
target_include_directories(uavplan_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_export PUBLIC uavplan::mission uavplan::plan uavplan::geometry
                      PRIVATE uavplan::fine uavplan::util uavplan::octomap uavplan::warnings)
