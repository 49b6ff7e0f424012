uavplan_add_test(test_util
  SOURCES json_reader_test.cpp parallel_test.cpp seed_test.cpp atomic_write_test.cpp
          input_error_test.cpp
  LIBS uavplan::util nlohmann_json::nlohmann_json)
