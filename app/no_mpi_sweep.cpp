// `sweep --mpi` in a build without MPI (UAVPLAN_MPI=OFF): a usage error, exit 2.
#include "app/plan_commands.hpp"
#include "util/input_error.hpp"

namespace uavplan::app {

int cmd_sweep_mpi(const SweepCliOptions& /*o*/, std::ostream& /*out*/, std::ostream& /*err*/) {
  throw util::InputError("--mpi", "",
                         "this uavplan was built without MPI; configure with -DUAVPLAN_MPI=ON "
                         "(needs OpenMPI: libopenmpi-dev), or run shards with --shard I/N");
}

}  // namespace uavplan::app
