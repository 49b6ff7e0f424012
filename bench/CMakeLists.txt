# One program per claim, run by hand (each prints what it measures; docs/ give the commands and
# figures). Never part of ctest.
function(uavplan_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} uavplan::warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE UAVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

foreach(layer channel coarse fine geometry plan planner render)
  add_subdirectory(${layer})
endforeach()
