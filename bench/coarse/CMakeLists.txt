uavplan_add_bench(bench_coarse_paper SOURCES paper_bench.cpp LIBS uavplan::coarse)
uavplan_add_bench(bench_coarse_energy SOURCES energy_bench.cpp LIBS uavplan::coarse)
uavplan_add_bench(bench_coarse_exact SOURCES exact_bench.cpp LIBS uavplan::coarse)
uavplan_add_bench(bench_coarse_sweep SOURCES sweep_bench.cpp LIBS uavplan::coarse)
