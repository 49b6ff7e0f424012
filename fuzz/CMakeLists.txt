# libFuzzer targets (configure with -DUAVPLAN_FUZZ=ON and CXX=clang++; scripts/fuzz-smoke.sh does).
# The fuzzers are built from the reader libraries' sources directly, so that the readers carry the
# fuzzer's coverage instrumentation and ASan/UBSan whatever the rest of the tree is built with.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "UAVPLAN_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

# uavplan_util links Threads::Threads, found in util/ (an imported target is not visible here).
find_package(Threads REQUIRED)

set(UAVPLAN_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                       -fno-omit-frame-pointer -g)

# The reader libraries whose sources are compiled with the fuzzer flags (once, as an object
# library fuzz_objects_<lib> shared by every fuzzer). Any other library they link (channel,
# geometry, nlohmann, ...) is linked as built: the readers' findings are in their own code. The
# shared leaf uavplan_util, once it exists, is one of them: the readers are built on its JSON
# reader.
set(UAVPLAN_FUZZ_INSTRUMENTED uavplan_mission uavplan_plan)
if(TARGET uavplan_util)
  list(APPEND UAVPLAN_FUZZ_INSTRUMENTED uavplan_util)
endif()

# The real name of a library as written in a link list (an alias such as uavplan::mission
# resolves to uavplan_mission).
function(uavplan_fuzz_real_name out dep)
  set(real ${dep})
  if(TARGET ${dep})
    get_target_property(aliased ${dep} ALIASED_TARGET)
    if(aliased)
      set(real ${aliased})
    endif()
  endif()
  set(${out} ${real} PARENT_SCOPE)
endfunction()

# fuzz_objects_<lib>: every source of lib (its SOURCES property, so the list cannot fall behind)
# with the fuzzer flags. It links what lib links, with each instrumented library replaced by its
# own fuzz_objects_ target: linking the uninstrumented archive too would give two copies of a
# reader. Sets <out> to the instrumented libraries lib links.
function(uavplan_fuzz_objects lib out)
  set(instrumented_deps)
  get_target_property(deps ${lib} LINK_LIBRARIES)
  if(NOT deps)
    set(deps)
  endif()
  foreach(dep IN LISTS deps)
    uavplan_fuzz_real_name(real ${dep})
    if(real IN_LIST UAVPLAN_FUZZ_INSTRUMENTED)
      list(APPEND instrumented_deps ${real})
    endif()
  endforeach()
  set(${out} ${instrumented_deps} PARENT_SCOPE)
  if(TARGET fuzz_objects_${lib})
    return()
  endif()
  get_target_property(lib_sources ${lib} SOURCES)
  get_target_property(lib_dir ${lib} SOURCE_DIR)
  set(sources)
  foreach(src IN LISTS lib_sources)
    cmake_path(ABSOLUTE_PATH src BASE_DIRECTORY ${lib_dir})
    list(APPEND sources ${src})
  endforeach()
  add_library(fuzz_objects_${lib} OBJECT ${sources})
  target_include_directories(fuzz_objects_${lib} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(fuzz_objects_${lib} PRIVATE ${UAVPLAN_FUZZ_FLAGS})
  target_link_libraries(fuzz_objects_${lib} PRIVATE uavplan::warnings)
  foreach(dep IN LISTS deps)
    uavplan_fuzz_real_name(real ${dep})
    if(real IN_LIST UAVPLAN_FUZZ_INSTRUMENTED)
      target_link_libraries(fuzz_objects_${lib} PUBLIC fuzz_objects_${real})
    elseif(NOT real STREQUAL "uavplan_warnings")
      # Imported targets are visible only below the folder that found them.
      if(dep MATCHES "::" AND NOT TARGET ${dep})
        message(FATAL_ERROR "fuzz: ${lib} links ${dep}, which is not visible here: find it in "
                            "cmake/Dependencies.cmake (or in fuzz/CMakeLists.txt)")
      endif()
      target_link_libraries(fuzz_objects_${lib} PUBLIC ${dep})
    endif()
  endforeach()
endfunction()

# uavplan_add_fuzzer(NAME SOURCE file.cpp TARGETS lib...): the fuzzer NAME from SOURCE and the
# instrumented objects of the libraries TARGETS and of every instrumented library they link. An
# object library's objects reach only the targets that link it directly, so the closure is
# linked here one by one.
function(uavplan_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SOURCE" "TARGETS")
  set(queue ${arg_TARGETS})
  set(done)
  while(queue)
    list(POP_FRONT queue lib)
    if(lib IN_LIST done)
      continue()
    endif()
    list(APPEND done ${lib})
    uavplan_fuzz_objects(${lib} deps)
    list(APPEND queue ${deps})
  endwhile()
  add_executable(${name} ${arg_SOURCE})
  target_compile_options(${name} PRIVATE ${UAVPLAN_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${UAVPLAN_FUZZ_FLAGS})
  list(TRANSFORM done PREPEND fuzz_objects_)
  target_link_libraries(${name} PRIVATE ${done} uavplan::warnings)
endfunction()

# The mission reader (mission/mission_io), the OpenCelliD station-file reader
# (mission/station_file), the update-file reader of `uavplan replan` (mission/update), the
# plan-file reader (plan/plan_io) and the re-plan state reader (planner/replan_state).
uavplan_add_fuzzer(fuzz_mission_reader SOURCE fuzz_mission_reader.cpp TARGETS uavplan_mission)
uavplan_add_fuzzer(fuzz_station_file SOURCE fuzz_station_file.cpp TARGETS uavplan_mission)
uavplan_add_fuzzer(fuzz_update_reader SOURCE fuzz_update_reader.cpp TARGETS uavplan_mission)
uavplan_add_fuzzer(fuzz_plan_reader SOURCE fuzz_plan_reader.cpp TARGETS uavplan_mission
                   uavplan_plan)
# The re-plan state reader of `uavplan replan --state` (planner/replan_state): the planner's
# sources carry the instrumentation (coarse, fine, channel, geometry are linked as built). It
# reads the mission and plan it checks states against from fuzz/replan_state/.
uavplan_add_fuzzer(fuzz_replan_state SOURCE fuzz_replan_state.cpp TARGETS uavplan_planner)
target_compile_definitions(fuzz_replan_state PRIVATE UAVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
