uavplan_add_bench(bench_two_level SOURCES two_level_bench.cpp
                  LIBS uavplan::planner uavplan::plan uavplan::mission)
uavplan_add_bench(bench_replan SOURCES replan_bench.cpp
                  LIBS uavplan::planner uavplan::plan uavplan::mission)
# Scale missions: the generator as a tool, and the planning-cost bench over it.
uavplan_add_bench(make_scale_mission SOURCES make_scale_mission.cpp LIBS)
uavplan_add_bench(bench_scale SOURCES scale_bench.cpp
                  LIBS uavplan::planner uavplan::plan uavplan::mission)
# The lazy search's heuristics on the scale missions' bounds maps (no voxel map built).
uavplan_add_bench(bench_lazy_heuristic SOURCES heuristic_bench.cpp
                  LIBS uavplan::planner uavplan::mission uavplan::coarse)
uavplan_add_bench(bench_replan_incremental SOURCES replan_incremental_bench.cpp
                  LIBS uavplan::planner uavplan::plan uavplan::mission uavplan::util)
# The coarse fleet planner (CBS over pads) on random fleets; README "Fleets".
uavplan_add_bench(bench_fleet SOURCES fleet_bench.cpp LIBS uavplan::coarse)
