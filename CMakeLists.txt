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
# Tests (tests/, GoogleTest) only when uavplan is the top-level project and BUILD_TESTING (CTest's
# option, ON by default) is set; a project embedding uavplan gets the libraries alone.
if(PROJECT_IS_TOP_LEVEL)
  include(CTest)
endif()

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)

if(UAVPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The layer order, leaves first: an include may point down this list only, never into another
# layer's detail/ (DESIGN.md; the Style.Layering test checks every include against it). python
# is a planned layer without a folder yet. UAVPLAN_LAYERS are the ones built.
set(UAVPLAN_LAYER_ORDER
    util channel geometry coarse mission fine plan export planner render app python)
set(UAVPLAN_LAYERS util channel geometry coarse mission fine plan export planner render app)
foreach(layer IN LISTS UAVPLAN_LAYERS)
  add_subdirectory(${layer})
endforeach()

if(PROJECT_IS_TOP_LEVEL AND BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(UAVPLAN_BENCH)
  add_subdirectory(bench)
endif()
if(UAVPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()
