uavplan_add_bench(bench_channel_coverage SOURCES coverage_bench.cpp LIBS uavplan::channel)
uavplan_add_bench(bench_channel_models SOURCES models_bench.cpp LIBS uavplan::channel)
