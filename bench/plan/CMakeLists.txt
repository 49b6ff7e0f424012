# Large inputs (issue 12 §2): reading 10^5–10^6 stations, the coverage field over them, and
# verify with the verifier's station index against the scan, on an 800 km mission.
uavplan_add_bench(bench_large_inputs SOURCES large_inputs_bench.cpp
                  LIBS uavplan::plan uavplan::mission uavplan::channel)
