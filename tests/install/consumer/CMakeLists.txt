# A project outside uavplan's tree: what a user writes to plan with the installed package.
cmake_minimum_required(VERSION 3.25)
project(uavplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(uavplan 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE uavplan::uavplan)
# A single layer's target works on its own too.
add_executable(consumer_coarse coarse_only.cpp)
target_link_libraries(consumer_coarse PRIVATE uavplan::coarse)
