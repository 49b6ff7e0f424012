uavplan_add_bench(bench_two_level SOURCES two_level_bench.cpp
                  LIBS uavplan::planner uavplan::plan uavplan::mission)
uavplan_add_bench(bench_replan SOURCES replan_bench.cpp
                  LIBS uavplan::planner uavplan::plan uavplan::mission)
uavplan_add_bench(bench_replan_incremental SOURCES replan_incremental_bench.cpp
                  LIBS uavplan::planner uavplan::plan uavplan::mission uavplan::util)
