# Every third-party library, found once here. scripts/install-deps.sh installs the Debian packages.
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(octomap REQUIRED CONFIG)
find_package(fcl REQUIRED CONFIG)
find_package(NLopt REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
if(PROJECT_IS_TOP_LEVEL AND BUILD_TESTING)
  find_package(GTest REQUIRED)
endif()
find_package(PkgConfig REQUIRED)
# Never OpenGL::GL / libGL before OSMesa: glvnd would take every gl call and render black.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# GeographicLib: Debian's package ships pkg-config and a Find module, no CMake config package.
# Imported targets' include directories are SYSTEM for their users.
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
add_library(uavplan::geographiclib ALIAS PkgConfig::GEOGRAPHICLIB)
# libcsv (RFC 4180 CSV, streaming, strict mode): one header and one library, no pkg-config file.
find_path(LIBCSV_INCLUDE_DIR csv.h REQUIRED)
find_library(LIBCSV_LIBRARY csv REQUIRED)
add_library(uavplan_libcsv INTERFACE)
target_include_directories(uavplan_libcsv SYSTEM INTERFACE ${LIBCSV_INCLUDE_DIR})
target_link_libraries(uavplan_libcsv INTERFACE ${LIBCSV_LIBRARY})
add_library(uavplan::libcsv ALIAS uavplan_libcsv)

# OctoMap's config exports plain variables and non-namespaced targets; wrap them so that its
# headers are SYSTEM includes for everyone who links uavplan::octomap.
add_library(uavplan_octomap INTERFACE)
target_include_directories(uavplan_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(uavplan_octomap INTERFACE ${OCTOMAP_LIBRARIES})
add_library(uavplan::octomap ALIAS uavplan_octomap)

if(UAVPLAN_BENCH)
  find_package(ompl CONFIG QUIET)
  if(ompl_FOUND OR OMPL_FOUND)
    add_library(uavplan_ompl INTERFACE)
    target_include_directories(uavplan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(uavplan_ompl INTERFACE ${OMPL_LIBRARIES})
    add_library(uavplan::ompl ALIAS uavplan_ompl)
  endif()
endif()

# OpenMPI for `uavplan sweep --mpi` (app/mpi_sweep.cpp): UAVPLAN_MPI is on by default when
# FindMPI finds Open MPI (libopenmpi-dev); without it `--mpi` is a usage error and shards
# (--shard I/N, `uavplan merge`) remain. Only MPI's C API is used: skip the C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
set(MPI_DETERMINE_LIBRARY_VERSION ON)  # MPI_CXX_LIBRARY_VERSION_STRING names the vendor
find_package(MPI COMPONENTS CXX QUIET)
set(uavplan_mpi_default OFF)
if(MPI_CXX_FOUND AND MPI_CXX_LIBRARY_VERSION_STRING MATCHES "Open MPI")
  set(uavplan_mpi_default ON)
endif()
option(UAVPLAN_MPI "Build `uavplan sweep --mpi` (needs OpenMPI)" ${uavplan_mpi_default})
if(UAVPLAN_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "UAVPLAN_MPI=ON but no MPI found; install libopenmpi-dev "
                      "(scripts/install-deps.sh) or configure with -DUAVPLAN_MPI=OFF")
endif()
