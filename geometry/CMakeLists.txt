add_library(uavplan_geometry grid.cpp shapes.cpp world.cpp)
add_library(uavplan::geometry ALIAS uavplan_geometry)
target_include_directories(uavplan_geometry PUBLIC ${PROJECT_SOURCE_DIR})
# OctoMap and FCL stay private: no public header of this folder includes them.
target_link_libraries(uavplan_geometry PUBLIC Eigen3::Eigen
                      PRIVATE uavplan::octomap fcl uavplan::warnings)
