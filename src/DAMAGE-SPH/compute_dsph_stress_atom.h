/* -*- c++ -*- DAMAGE-SPH: compute dsph/stress/atom
   Per-particle stress measures of the current state for dump custom,
   dump image, compute reduce and atom-style variables. */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(dsph/stress/atom,ComputeDSPHStressAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_DSPH_STRESS_ATOM_H
#define LMP_COMPUTE_DSPH_STRESS_ATOM_H

#include "compute.h"

#include "dsph_state.h"

namespace DSPH {
struct SolidModel;
}

namespace LAMMPS_NS {

class ComputeDSPHStressAtom : public Compute {
 public:
  ComputeDSPHStressAtom(class LAMMPS *, int, char **);
  ~ComputeDSPHStressAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

  enum { PRESSURE, VON_MISES, SIGMA_MAX, SXX, SYY, SZZ, SXY, SXZ, SYZ, DAMAGE, NCOLS };

 private:
  int nmax;
  int damaged;
  double **values;
  class Pair *pair;
  const DSPH::SolidModel *model = nullptr;    // the state's (dsph_model.h)
  class Fix *integrator;    // found by style: its sums by compute_vector()
  DSPHState::View state;
};

}    // namespace LAMMPS_NS

#endif
#endif
