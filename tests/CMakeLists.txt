include(GoogleTest)

# uavplan_add_test(NAME SOURCES ... LIBS ... [LABELS ...] [FILTER gtest-filter])
# One GoogleTest executable; every TEST becomes its own ctest entry. Label `slow` marks
# statistical studies that the sanitizer job skips (ctest -LE slow). FILTER registers only the
# tests it matches (--gtest_filter syntax): the others are registered by a second
# gtest_discover_tests with their own labels (tests/coarse/CMakeLists.txt).
function(uavplan_add_test name)
  cmake_parse_arguments(T "" "FILTER" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock uavplan::warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE UAVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             UAVPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(props "")
  if(T_LABELS)
    set(props PROPERTIES LABELS "${T_LABELS}")
  endif()
  if(T_FILTER)
    list(APPEND props TEST_FILTER "${T_FILTER}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${props})
endfunction()

foreach(layer IN LISTS UAVPLAN_LAYERS)
  add_subdirectory(${layer})
endforeach()
add_subdirectory(style)

# Style (DESIGN.md): every C++ file of ours matches .clang-format (Google, 100 columns). Runs when
# clang-format is installed (it is on this project's machines; install-deps.sh names it).
find_program(UAVPLAN_CLANG_FORMAT NAMES clang-format clang-format-14)
if(UAVPLAN_CLANG_FORMAT)
  set(uavplan_format_globs "")
  foreach(folder IN LISTS UAVPLAN_LAYERS ITEMS python tests bench fuzz)
    list(APPEND uavplan_format_globs ${PROJECT_SOURCE_DIR}/${folder}/*.[ch]pp)
  endforeach()
  file(GLOB_RECURSE uavplan_format_sources CONFIGURE_DEPENDS ${uavplan_format_globs})
  add_test(NAME Style.ClangFormat
           COMMAND ${UAVPLAN_CLANG_FORMAT} --dry-run --Werror ${uavplan_format_sources})
endif()
