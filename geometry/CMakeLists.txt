add_library(uavplan_geometry grid.cpp)
add_library(uavplan::geometry ALIAS uavplan_geometry)
target_include_directories(uavplan_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_geometry PUBLIC Eigen3::Eigen PRIVATE uavplan::warnings)
