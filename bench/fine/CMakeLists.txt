uavplan_add_bench(bench_fine_voxel_maps SOURCES voxel_map_bench.cpp LIBS uavplan::fine)
uavplan_add_bench(bench_fine_quality SOURCES fine_quality_bench.cpp LIBS uavplan::fine)
# The OMPL peer (docs/fine.md) only where the optional OMPL wrapper exists.
if(TARGET uavplan::ompl)
  uavplan_add_bench(bench_fine_ompl_peer SOURCES ompl_peer_bench.cpp LIBS uavplan::fine uavplan::ompl)
endif()
