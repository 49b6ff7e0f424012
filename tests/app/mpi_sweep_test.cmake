# SweepCli.MpiMatchesSingleProcess (cmake -P; UAVPLAN, MPIEXEC, WORK given with -D):
# 1. `mpirun -np 2 uavplan sweep --mpi` writes the single process's sweep.csv and sweep.png, byte
#    for byte (with the paper learner, whose gaps are doubles gathered from the other rank);
# 2. with --shard, the ranks split a part and merging it with a plain part gives the same CSV;
# 3. bad input on one rank only (MPMD: rank 1 runs in a folder without the mission) ends both
#    ranks with exit 2 and one message; so does a usage error.
set(mpirun ${MPIEXEC} --allow-run-as-root --oversubscribe -q)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/a ${WORK}/b)
set(mission_text [=[{ "name": "fig4-small", "seed": 3,
  "grid": { "rows": 20, "cols": 20, "cell_m": 800 },
  "uav": { "speed_mps": 13.333333333333334, "endurance_s": 600 },
  "start": [1, 1], "destination": [14, 14], "power_stations": [[14, 14]],
  "coarse": { "episodes": 300 } }
]=])
file(WRITE ${WORK}/a/m.json "${mission_text}")
set(sweep sweep m.json --ps 2:10 --trials 4 --paper -q)

function(run what expect_code)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK}/a RESULT_VARIABLE code
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code STREQUAL expect_code)
    message(FATAL_ERROR "${what}: exit ${code}, expected ${expect_code}\n${out}\n${err}")
  endif()
  set(last_err "${err}" PARENT_SCOPE)
endfunction()
function(same a b)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a} ${b} RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${a} and ${b} differ")
  endif()
endfunction()

run("single process" 0 ${UAVPLAN} ${sweep} --threads 2 -o single)
run("mpirun -np 2" 0 ${mpirun} -np 2 ${UAVPLAN} ${sweep} --mpi --threads 1 -o mpi)
same(${WORK}/a/single/sweep.csv ${WORK}/a/mpi/sweep.csv)
same(${WORK}/a/single/sweep.png ${WORK}/a/mpi/sweep.png)

run("part 1/2 over 2 ranks" 0 ${mpirun} -np 2 ${UAVPLAN} ${sweep} --mpi --threads 1 --shard 1/2
    -o parts)
run("part 2/2" 0 ${UAVPLAN} ${sweep} --shard 2/2 -o parts)
run("merge" 0 ${UAVPLAN} merge parts -o merged -q)
same(${WORK}/a/single/sweep.csv ${WORK}/a/merged/sweep.csv)

# Rank 0 finds m.json (folder a), rank 1 does not (folder b).
run("bad input on rank 1" 2 ${mpirun} -np 1 -wdir ${WORK}/a ${UAVPLAN} ${sweep} --mpi -o bad :
    -np 1 -wdir ${WORK}/b ${UAVPLAN} ${sweep} --mpi -o bad)
string(REGEX MATCHALL "\n" lines "${last_err}")
list(LENGTH lines line_count)
if(NOT line_count EQUAL 1 OR NOT last_err MATCHES "^m.json: cannot open the mission file")
  message(FATAL_ERROR "expected one line naming m.json, got:\n${last_err}")
endif()
if(EXISTS ${WORK}/a/bad/sweep.csv)
  message(FATAL_ERROR "a failed MPI sweep wrote bad/sweep.csv")
endif()
# A usage error: every rank stops before MPI; rank 0 alone says so.
run("usage error" 2 ${mpirun} -np 2 ${UAVPLAN} ${sweep} --mpi --trails 3 -o bad)
string(REGEX MATCHALL "\n" lines "${last_err}")
list(LENGTH lines line_count)
if(NOT line_count EQUAL 1 OR NOT last_err MATCHES "^uavplan: usage error: ")
  message(FATAL_ERROR "expected one usage error line, got:\n${last_err}")
endif()
message(STATUS "MPI sweep: identical to the single process; bad input: one message, exit 2")
