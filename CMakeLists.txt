cmake_minimum_required(VERSION 3.25)
project(uavplan VERSION 0.1.0 DESCRIPTION "Hierarchical RL planner for cellular-connected UAVs"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(UAVPLAN_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(UAVPLAN_BENCH "Build the benchmark programs in bench/" ON)
option(UAVPLAN_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)

if(UAVPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Layers, leaves first; dependencies point down this list only (see DESIGN.md).
set(UAVPLAN_LAYERS channel geometry coarse mission fine plan export planner render app)
foreach(layer IN LISTS UAVPLAN_LAYERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

enable_testing()
add_subdirectory(tests)
if(UAVPLAN_BENCH)
  add_subdirectory(bench)
endif()
if(UAVPLAN_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
