# util: the leaf every layer may use — input errors, the strict JSON reader, the parallel-for,
# the seed mixer and the atomic file write. nlohmann-json is public: the reader's interface takes
# nlohmann::json values (its header only forward-declares them).
add_library(uavplan_util input_error.cpp json_reader.cpp atomic_write.cpp)
add_library(uavplan::util ALIAS uavplan_util)
target_include_directories(uavplan_util PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_util PUBLIC nlohmann_json::nlohmann_json PRIVATE uavplan::warnings)
find_package(Threads REQUIRED)
target_link_libraries(uavplan_util PUBLIC Threads::Threads)
