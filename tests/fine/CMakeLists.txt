uavplan_add_test(test_fine SOURCES free_space_test.cpp voxel_map_test.cpp fine_planner_test.cpp
                 energy_field_test.cpp smoothing_test.cpp LIBS uavplan::fine)
# The fine quality study (docs/fine.md) over 500 seeded random macro cells (about 5 s in Release, ~70 s under ASan).
uavplan_add_test(test_fine_quality SOURCES fine_quality_test.cpp LIBS uavplan::fine LABELS slow)
