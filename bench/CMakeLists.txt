# One program per claim; run them by hand or with scripts/bench.sh. Never part of ctest.
function(uavplan_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} uavplan::warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE UAVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

foreach(layer IN LISTS UAVPLAN_LAYERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
