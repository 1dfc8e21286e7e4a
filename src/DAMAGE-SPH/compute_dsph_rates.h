/* -*- c++ -*- DAMAGE-SPH: compute DSPH/RATES (internal)
   The rate pass of a dsph/solid step: at the half-step state (positions
   x - dt/2 v_eval, velocities v_eval) the density rate, which it writes
   into the state (dsph_drho), and the velocity gradient of each owned
   particle (plain, adjoint or corrected, as pair_style dsph/solid says).
   Created by fix dsph/integrate, which calls it from pre_force and turns
   the gradient into stress and damage rates; it shares the pair style's
   neighbour list and needs none of its code. */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(DSPH/RATES,ComputeDSPHRates);
// clang-format on
#else

#ifndef LMP_COMPUTE_DSPH_RATES_H
#define LMP_COMPUTE_DSPH_RATES_H

#include "compute.h"

#include "dsph_rows.h"
#include "dsph_state.h"

namespace DSPH {
struct SolidModel;
}

namespace LAMMPS_NS {

class ComputeDSPHRates : public Compute {
 public:
  ComputeDSPHRates(class LAMMPS *, int, char **);
  ~ComputeDSPHRates() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // drho/dt into the state, the velocity gradient of each owned particle
  // into velocity_gradient() (row major 3x3)
  void rate_pass();
  const DSPH::Rows<9> &velocity_gradient() const { return vgrad; }

  // instantiated by the dispatch of rate_pass(): kernel, dimension - 2,
  // list kind (dsph_pair_loop.h), gradient weights
  template <int SHAPE, int DIM_2, int LIST, int GRAD> void run();

 private:
  class NeighList *list = nullptr;
  class FixDSPHState *store = nullptr;
  const DSPH::SolidModel *model = nullptr;
  DSPHState::View state;
  int nmax = 0;
  DSPH::Rows<3> xhalf;      // half-step position x - dt/2 v_eval
  DSPH::Rows<9> vgrad;      // velocity gradient, row major 3x3
  DSPH::Rows<9> vmoment;    // kernel moment sum V_j (x_j - x_i) (x) grad_i W
  double *pmass = nullptr, *pvol = nullptr;    // mass, volume m/rho
  int *pmat = nullptr;           // material index, -1 for none
  bool send_rho = true;          // this forward communication also sends rho

  void grow(int n);
  void destroy();
  void finish_gradient();
};

}    // namespace LAMMPS_NS

#endif
#endif
