# uavplan_warnings: the project's warning flags as an INTERFACE target. Link it PRIVATE to our own
# targets only; third-party headers come in as SYSTEM (imported targets) so their noise stays out.
add_library(uavplan_warnings INTERFACE)
target_compile_options(uavplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast)
add_library(uavplan::warnings ALIAS uavplan_warnings)
