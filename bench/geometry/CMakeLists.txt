uavplan_add_bench(bench_geometry_clearance SOURCES clearance_bench.cpp LIBS uavplan::geometry)
