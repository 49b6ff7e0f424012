# `cmake --install build --prefix P` (issue #15): the libraries of every layer in UAVPLAN_LAYERS,
# their public headers under P/include/uavplan/<layer>/, the `uavplan` executable and a CMake
# package (uavplanConfig.cmake, version file, targets uavplan::<library> and uavplan::uavplan).
#
# Nothing here names a layer: the targets are the ones each layer folder defines
# (BUILDSYSTEM_TARGETS), so a new layer is installed by adding it to UAVPLAN_LAYERS. Include this
# file after the layers' add_subdirectory loop.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(UAVPLAN_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/uavplan"
    CACHE STRING "Where the CMake package files go, relative to the install prefix")
# Sources include headers rooted at the repository ("mission/mission.hpp"); installed headers
# keep that form under include/uavplan, so this folder is on every installed target's path.
set(uavplan_header_root "${CMAKE_INSTALL_INCLUDEDIR}/uavplan")

# uavplan_public_headers(<layer> <out-var>): the layer's headers outside detail/, plus the detail/
# headers those include (transitively), as paths relative to the source root.
function(uavplan_public_headers layer out)
  file(GLOB_RECURSE all RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/${layer}/*.hpp)
  set(todo "")
  foreach(h IN LISTS all)
    if(NOT h MATCHES "/detail/")
      list(APPEND todo ${h})
    endif()
  endforeach()
  set(done "")
  while(todo)
    list(POP_FRONT todo h)
    if(h IN_LIST done)
      continue()
    endif()
    list(APPEND done ${h})
    file(STRINGS ${PROJECT_SOURCE_DIR}/${h} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    foreach(line IN LISTS lines)
      if(line MATCHES "\"([a-z_0-9]+/detail/[^\"]+)\"" AND EXISTS ${PROJECT_SOURCE_DIR}/${CMAKE_MATCH_1})
        list(APPEND todo ${CMAKE_MATCH_1})
      endif()
    endforeach()
  endwhile()
  list(SORT done)
  set(${out} ${done} PARENT_SCOPE)
endfunction()

# The library targets to export: those of every layer, and every non-imported target they link
# (helper INTERFACE targets such as uavplan_octomap or uavplan_warnings), found by walking the
# link lists. Imported third-party targets are collected for the config's find_dependency lines.
set(uavplan_export_targets "")
set(uavplan_layer_libraries "")
set(uavplan_imported_deps "")
set(todo "")
foreach(layer IN LISTS UAVPLAN_LAYERS)
  get_property(targets DIRECTORY ${layer} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE")
      install(TARGETS ${t} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    elseif(type MATCHES "^(STATIC|SHARED|INTERFACE)_LIBRARY$")
      list(APPEND uavplan_layer_libraries ${t})
      list(APPEND todo ${t})
    endif()
  endforeach()
  uavplan_public_headers(${layer} headers)
  foreach(h IN LISTS headers)
    get_filename_component(dir ${h} DIRECTORY)
    install(FILES ${h} DESTINATION ${uavplan_header_root}/${dir})
  endforeach()
endforeach()
while(todo)
  list(POP_FRONT todo t)
  get_target_property(real ${t} ALIASED_TARGET)
  if(real)
    set(t ${real})
  endif()
  get_target_property(imported ${t} IMPORTED)
  if(imported)
    list(APPEND uavplan_imported_deps ${t})
    continue()
  endif()
  if(t IN_LIST uavplan_export_targets)
    continue()
  endif()
  list(APPEND uavplan_export_targets ${t})
  get_target_property(type ${t} TYPE)
  set(links "")
  foreach(prop INTERFACE_LINK_LIBRARIES LINK_LIBRARIES)
    if(prop STREQUAL "LINK_LIBRARIES" AND type STREQUAL "INTERFACE_LIBRARY")
      continue()
    endif()
    get_target_property(items ${t} ${prop})
    if(items)
      list(APPEND links ${items})
    endif()
  endforeach()
  foreach(item IN LISTS links)
    if(item MATCHES "^\\$<LINK_ONLY:(.+)>$")
      set(item ${CMAKE_MATCH_1})
    endif()
    if(TARGET ${item})
      list(APPEND todo ${item})
    endif()
  endforeach()
endwhile()
list(REMOVE_DUPLICATES uavplan_imported_deps)

foreach(t IN LISTS uavplan_export_targets)
  # uavplan_planner → uavplan::planner, uavplan_octomap → uavplan::octomap (the build's aliases).
  string(REGEX REPLACE "^uavplan_" "" export_name ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${export_name})
  # The layers put the source root on their include path; in the install tree it is
  # include/uavplan (added by INCLUDES DESTINATION below).
  get_target_property(dirs ${t} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs)
    set(fixed "")
    foreach(d IN LISTS dirs)
      if(d STREQUAL PROJECT_SOURCE_DIR)
        set(d "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
      endif()
      list(APPEND fixed "${d}")
    endforeach()
    set_target_properties(${t} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${fixed}")
  endif()
endforeach()

# uavplan::uavplan: every layer library and the umbrella header uavplan/uavplan.hpp. (The name
# `uavplan` is the executable's, hence uavplan_all.)
configure_file(${PROJECT_SOURCE_DIR}/cmake/uavplan.hpp.in
               ${PROJECT_BINARY_DIR}/include/uavplan/uavplan.hpp @ONLY)
add_library(uavplan_all INTERFACE)
add_library(uavplan::uavplan ALIAS uavplan_all)
set_target_properties(uavplan_all PROPERTIES EXPORT_NAME uavplan)
target_include_directories(uavplan_all INTERFACE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                           $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(uavplan_all INTERFACE ${uavplan_layer_libraries})
install(FILES ${PROJECT_BINARY_DIR}/include/uavplan/uavplan.hpp DESTINATION ${uavplan_header_root})

install(TARGETS ${uavplan_export_targets} uavplan_all EXPORT uavplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${uavplan_header_root})
install(EXPORT uavplanTargets NAMESPACE uavplan:: DESTINATION ${UAVPLAN_INSTALL_CMAKEDIR})

# find_dependency lines for the config, one per imported target the exported ones link. The
# libraries are static, so a consumer's link needs every one of them, public or private; the
# private ones come in as $<LINK_ONLY:...> (no include path, no flags). A new third-party target
# must be added to this table (configuring fails until it is, rather than the consumer's build).
set(UAVPLAN_CONFIG_DEPENDENCIES "")
foreach(dep IN LISTS uavplan_imported_deps)
  if(dep STREQUAL "Eigen3::Eigen")
    set(line "find_dependency(Eigen3 3.4 CONFIG)")
  elseif(dep STREQUAL "Threads::Threads")
    set(line "find_dependency(Threads)")
  elseif(dep STREQUAL "fcl")
    set(line "find_dependency(fcl CONFIG)")
  elseif(dep STREQUAL "NLopt::nlopt")
    set(line "find_dependency(NLopt CONFIG)")
  elseif(dep STREQUAL "nlohmann_json::nlohmann_json")
    set(line "find_dependency(nlohmann_json 3.10)")
  elseif(dep STREQUAL "MPI::MPI_CXX")
    set(line "set(MPI_CXX_SKIP_MPICXX ON)\nfind_dependency(MPI COMPONENTS CXX)")
  elseif(dep STREQUAL "CLI11::CLI11")
    set(line "find_dependency(CLI11)")
  elseif(dep MATCHES "^PkgConfig::(.+)$")
    string(TOLOWER ${CMAKE_MATCH_1} module)
    set(line "uavplan_pkg_dependency(${CMAKE_MATCH_1} ${module})")
  else()
    message(FATAL_ERROR "cmake/Install.cmake: the installed targets link ${dep}; add its "
                        "find_dependency line to the table in this file")
  endif()
  string(APPEND UAVPLAN_CONFIG_DEPENDENCIES "${line}  # ${dep}\n")
endforeach()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/uavplanConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/uavplanConfig.cmake
                              INSTALL_DESTINATION ${UAVPLAN_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/uavplanConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/uavplanConfig.cmake
              ${PROJECT_BINARY_DIR}/uavplanConfigVersion.cmake
        DESTINATION ${UAVPLAN_INSTALL_CMAKEDIR})
