/* -*- c++ -*- DAMAGE-SPH: fix dsph/ground
   Prescribed ground motion of a group of dsph/solid particles (the "ground"
   layer): sinusoidal per component, or an accelerogram read from a file
   (PEER .AT2 or plain columns).  After fix dsph/integrate has advanced the
   particles, their position and velocity are overwritten with the
   prescribed ones (x = x_ref + u_g(t), v = v_g(t)); their density and
   stress keep evolving through dsph/integrate.  The rest of the body feels
   the ground only through the SPH interactions.  The fix accumulates the
   work the ground does on the system, so that an energy balance closes:
     W = d(KE + E_elastic + PE) + E_dissipated. */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dsph/ground,FixDSPHGround);
// clang-format on
#else

#ifndef LMP_FIX_DSPH_GROUND_H
#define LMP_FIX_DSPH_GROUND_H

#include "fix.h"

#include "dsph_state.h"

namespace LAMMPS_NS {
namespace DSPHGround {
  class Motion;
}

class FixDSPHGround : public Fix {
 public:
  FixDSPHGround(class LAMMPS *, int, char **);
  ~FixDSPHGround() override;
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void pre_exchange() override {}
  void pre_force(int) override {}
  void initial_integrate(int) override;
  void final_integrate() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  // "v_eval" (dim 1): the ground velocity of the current step as the ground
  // particles' rates are evaluated with it, for fix dsph/absorb
  void *extract(const char *, int &) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  // prescribed ground acceleration, velocity and displacement (relative to
  // the position at t = 0, i.e. x - x_ref) at time t since the fix was defined
  void ground_state(double t, double *a, double *v, double *u) const;

 private:
  int style;                      // index of the kind of motion (DSPHGround::style_index)
  DSPHGround::Motion *motion;     // the kind, with its arguments
  int warned_end;

  double **xref;       // per-atom unwrapped position at t = 0
  double time_fix;     // time since the fix was defined (advanced by dt)
  double work_local;   // this rank's share of the cumulative work
  double work_old;     // this rank's sum f_g . du_g with the forces at the start of the step
  double step_du[3], step_vhalf[3];    // ground displacement and half-step velocity of the step
  double time_old;     // time_fix at the start of the step
  int stepped;         // a step has been made since the fix was defined
  double vel_eval[3];  // what extract("v_eval") points to
  class Fix *integrator;    // found by style: its sums by compute_vector()
  DSPHState::View state;

  void parse_args(int narg, char **arg);
  void set_state(bool positions);
  void reference_position(int i);
};

}    // namespace LAMMPS_NS

#endif
#endif
