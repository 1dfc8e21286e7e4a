/* -*- c++ -*- DAMAGE-SPH: accumulators (dissipated energy, work, counts)
   in restart files.  Each rank sums its own atoms' contributions and the
   global value is an MPI sum of the partial sums, so a restart that put the
   total on rank 0 would change the order of the additions: the continued
   sum would differ from the uninterrupted one in the last bits.  The
   partial sums of every rank are written instead; read on the same number
   of ranks, each rank continues its own, bit for bit; on another number of
   ranks, rank 0 takes the totals. */

#ifndef LMP_DSPH_RESTART_H
#define LMP_DSPH_RESTART_H

#include <mpi.h>

#include <vector>

namespace LAMMPS_NS {
namespace DSPHRestart {

  // on rank 0: {nprocs, partials of rank 0, partials of rank 1, ...}
  // (n values per rank); empty on the other ranks
  inline std::vector<double> gather_partials(MPI_Comm world, const double *local, int n)
  {
    int me, nprocs;
    MPI_Comm_rank(world, &me);
    MPI_Comm_size(world, &nprocs);
    std::vector<double> all(me == 0 ? static_cast<std::size_t>(n) * nprocs : 0);
    MPI_Gather(const_cast<double *>(local), n, MPI_DOUBLE, all.data(), n, MPI_DOUBLE, 0, world);
    if (me != 0) return {};
    all.insert(all.begin(), static_cast<double>(nprocs));
    return all;
  }

  // number of doubles gather_partials() wrote, from its first value
  inline int partials_size(const double *buf, int n)
  {
    return 1 + static_cast<int>(buf[0]) * n;
  }

  // this rank's partial sums from what gather_partials() wrote (`buf`, n
  // values per rank) and the `totals` written with them
  inline void restore_partials(MPI_Comm world, const double *buf, int n, const double *totals,
                               double *local)
  {
    int me, nprocs;
    MPI_Comm_rank(world, &me);
    MPI_Comm_size(world, &nprocs);
    const bool same = static_cast<int>(buf[0]) == nprocs;
    for (int k = 0; k < n; ++k)
      local[k] = same ? buf[1 + me * n + k] : (me == 0 ? totals[k] : 0.0);
  }

}    // namespace DSPHRestart
}    // namespace LAMMPS_NS

#endif
