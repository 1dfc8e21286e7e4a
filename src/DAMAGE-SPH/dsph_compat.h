/* -*- c++ -*- DAMAGE-SPH: the few LAMMPS API calls that changed after the
   29 Sep 2021 stable release, in one place. DSPH_LAMMPS_VERSION (yyyymmdd)
   is set by CMake from the version.h of the LAMMPS the package is built
   against. */

#ifndef LMP_DSPH_COMPAT_H
#define LMP_DSPH_COMPAT_H

#include "comm.h"
#include "compute.h"
#include "fix.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "pair.h"
#if DSPH_LAMMPS_VERSION < 20220324
#include "neigh_request.h"
#endif

#include <string>
#include <vector>

#ifndef DSPH_LAMMPS_VERSION
#error "DSPH_LAMMPS_VERSION must be defined (yyyymmdd of the LAMMPS version)"
#endif

namespace LAMMPS_NS {
namespace DSPHCompat {

  // the block of a DSPH::Rows<N> work array (dsph_rows.h): N x n doubles
  template <class Rows> inline void create_rows(Memory *memory, Rows &rows, int n, const char *name)
  {
    rows.data = static_cast<double *>(
        memory->smalloc(static_cast<bigint>(sizeof(double)) * Rows::cols * n, name));
  }
  template <class Rows> inline void destroy_rows(Memory *memory, Rows &rows)
  {
    memory->sfree(rows.data);
    rows.data = nullptr;
  }

  // neighbour list request: neighbor->request() + flags until 24Mar2022,
  // neighbor->add_request() with NeighConst flags since
  inline void request_neighbor_list(Pair *pair, Neighbor *neighbor, int instance_me, bool full)
  {
#if DSPH_LAMMPS_VERSION < 20220324
    int irequest = neighbor->request(pair, instance_me);
    if (full) {
      neighbor->requests[irequest]->half = 0;
      neighbor->requests[irequest]->full = 1;
    }
#else
    (void) instance_me;
    neighbor->add_request(pair, full ? NeighConst::REQ_FULL : NeighConst::REQ_DEFAULT);
#endif
  }

  // the same for a compute (a perpetual list: built with the pair's, of
  // which LAMMPS makes it a copy when both ask for the same kind)
  inline void request_neighbor_list(Compute *compute, Neighbor *neighbor, int instance_me,
                                    bool full)
  {
#if DSPH_LAMMPS_VERSION < 20220324
    int irequest = neighbor->request(compute, instance_me);
    neighbor->requests[irequest]->pair = 0;
    neighbor->requests[irequest]->compute = 1;
    if (full) {
      neighbor->requests[irequest]->half = 0;
      neighbor->requests[irequest]->full = 1;
    }
#else
    (void) instance_me;
    neighbor->add_request(compute, full ? NeighConst::REQ_FULL : NeighConst::REQ_DEFAULT);
#endif
  }

  // an occasional full list for a compute that needs one only when it is
  // invoked (neighbor->build_one), not at every reneighbouring
  inline void request_occasional_full_list(Compute *compute, Neighbor *neighbor, int instance_me)
  {
#if DSPH_LAMMPS_VERSION < 20220324
    int irequest = neighbor->request(compute, instance_me);
    neighbor->requests[irequest]->pair = 0;
    neighbor->requests[irequest]->compute = 1;
    neighbor->requests[irequest]->half = 0;
    neighbor->requests[irequest]->full = 1;
    neighbor->requests[irequest]->occasional = 1;
#else
    (void) instance_me;
    neighbor->add_request(compute, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
#endif
  }

  // forward/reverse communication of a style's per-atom data
  inline void forward_comm(Comm *comm, Pair *pair)
  {
#if DSPH_LAMMPS_VERSION < 20220324
    comm->forward_comm_pair(pair);
#else
    comm->forward_comm(pair);
#endif
  }
  inline void reverse_comm(Comm *comm, Pair *pair)
  {
#if DSPH_LAMMPS_VERSION < 20220324
    comm->reverse_comm_pair(pair);
#else
    comm->reverse_comm(pair);
#endif
  }
  inline void forward_comm(Comm *comm, Fix *fix)
  {
#if DSPH_LAMMPS_VERSION < 20220324
    comm->forward_comm_fix(fix);
#else
    comm->forward_comm(fix);
#endif
  }

  inline void forward_comm(Comm *comm, Compute *compute)
  {
#if DSPH_LAMMPS_VERSION < 20220324
    comm->forward_comm_compute(compute);
#else
    comm->forward_comm(compute);
#endif
  }
  inline void reverse_comm(Comm *comm, Compute *compute)
  {
#if DSPH_LAMMPS_VERSION < 20220324
    comm->reverse_comm_compute(compute);
#else
    comm->reverse_comm(compute);
#endif
  }

  // first fix of a given style (exact match), or nullptr
  inline Fix *find_fix_by_style(Modify *modify, const std::string &style)
  {
#if DSPH_LAMMPS_VERSION < 20220623
    for (int i = 0; i < modify->nfix; ++i)
      if (modify->fix[i] && style == modify->fix[i]->style) return modify->fix[i];
    return nullptr;
#else
    for (auto *fix : modify->get_fix_by_style("^" + style + "$")) return fix;
    return nullptr;
#endif
  }

  // fix by ID, or nullptr
  inline Fix *find_fix_by_id(Modify *modify, const std::string &id)
  {
#if DSPH_LAMMPS_VERSION < 20220623
    int ifix = modify->find_fix(id);
    return (ifix < 0) ? nullptr : modify->fix[ifix];
#else
    return modify->get_fix_by_id(id);
#endif
  }

  // all fixes, in definition order
  inline std::vector<Fix *> fix_list(Modify *modify)
  {
#if DSPH_LAMMPS_VERSION < 20220623
    std::vector<Fix *> list;
    for (int i = 0; i < modify->nfix; ++i)
      if (modify->fix[i]) list.push_back(modify->fix[i]);
    return list;
#else
    std::vector<Fix *> list;
    for (Fix *fix : modify->get_fix_list())
      if (fix) list.push_back(fix);
    return list;
#endif
  }

  // compute by ID, or nullptr
  inline Compute *find_compute_by_id(Modify *modify, const std::string &id)
  {
#if DSPH_LAMMPS_VERSION < 20220623
    int icompute = modify->find_compute(id);
    return (icompute < 0) ? nullptr : modify->compute[icompute];
#else
    return modify->get_compute_by_id(id);
#endif
  }

  // after a change of the timestep size: outputs scheduled in simulated
  // time (dump_modify every/time, 15Sep2022 on) recompute their next step,
  // as fix dt/reset does; earlier LAMMPS has no such outputs
  inline void output_reset_dt(Output *output)
  {
#if DSPH_LAMMPS_VERSION < 20220915
    (void) output;
#else
    output->reset_dt();
#endif
  }

}    // namespace DSPHCompat
}    // namespace LAMMPS_NS

#endif
