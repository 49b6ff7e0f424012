uavplan_add_bench(bench_two_level SOURCES two_level_bench.cpp
                  LIBS uavplan::planner uavplan::plan uavplan::mission)
uavplan_add_bench(bench_replan SOURCES replan_bench.cpp
                  LIBS uavplan::planner uavplan::plan uavplan::mission)
# Issue 13 §3: the coarse fleet planner (CBS over pads) on random fleets; README "Fleets".
uavplan_add_bench(bench_fleet SOURCES fleet_bench.cpp LIBS uavplan::coarse)
