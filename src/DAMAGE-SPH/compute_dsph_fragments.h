/* -*- c++ -*- DAMAGE-SPH: compute dsph/fragments
   Connected fragments of a group of dsph/solid particles: i and j are
   connected when they are closer than the pair cutoff 2h (or the
   cutoff keyword's distance) and both have
   D < damage_max (a fully damaged particle connects to nothing). Global
   vector: number of fragments (components of two or more particles), mass
   of the largest, number and mass of the free particles (components of
   one); per atom: the fragment ID, the smallest atom ID in the component. */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(dsph/fragments,ComputeDSPHFragments);
// clang-format on
#else

#ifndef LMP_COMPUTE_DSPH_FRAGMENTS_H
#define LMP_COMPUTE_DSPH_FRAGMENTS_H

#include "compute.h"

#include "dsph_state.h"

namespace DSPH {
struct SolidModel;
}

namespace LAMMPS_NS {

class ComputeDSPHFragments : public Compute {
 public:
  // vector entries (0-based): c_ID[1] is NFRAGMENTS
  enum { NFRAGMENTS, LARGEST_MASS, NFREE, FREE_MASS, NVALUES };

  ComputeDSPHFragments(class LAMMPS *, int, char **);
  ~ComputeDSPHFragments() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_vector() override;
  void compute_peratom() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

 private:
  double damage_max = 1.0;    // connected while max(D_i, D_j) < damage_max
  double cutoff = -1.0;       // connection distance; < 0: the pair cutoff 2h
  class NeighList *list = nullptr;
  const DSPH::SolidModel *model = nullptr;
  DSPHState::View state;
  int nmax = 0;
  tagint *label = nullptr;      // smallest atom ID reached so far, 0 outside the group
  int *bonds = nullptr;         // 1: in the group, with a material and D < damage_max
  double *fragment = nullptr;   // label as the per-atom output
  bool send_bonds = false;      // this forward communication also sends bonds

  void lookup();
  void find_fragments();
};

}    // namespace LAMMPS_NS

#endif
#endif
