add_library(uavplan_channel channel.cpp aerial.cpp antenna.cpp)
add_library(uavplan::channel ALIAS uavplan_channel)
target_include_directories(uavplan_channel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_channel PUBLIC Eigen3::Eigen PRIVATE uavplan::warnings)
