/* -*- c++ -*- DAMAGE-SPH: fix dsph/integrate
   Owns the per-particle state of pair_style dsph/solid as named custom
   per-atom arrays (dump custom d_/d2_, set, compute property/atom see them),
   migrates and restarts it, and advances it: velocity Verlet for x and v,
   with density and stress advanced like positions (leapfrog) from the
   half-step velocity between the two neighbour passes of dsph/solid, and
   damage by the trapezoidal rule. */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dsph/integrate,FixDSPHIntegrate);
// clang-format on
#else

#ifndef LMP_FIX_DSPH_INTEGRATE_H
#define LMP_FIX_DSPH_INTEGRATE_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixDSPHIntegrate : public Fix {
 public:
  // per-particle scalars and tensors; V_EVAL is the velocity the rates and
  // the viscosity of the current step are evaluated with (half step)
  enum Scalar { RHO, DAMAGE, VOL0, DRHO, DDAMAGE, EPS_EFF, EPS_MIN, NSCALAR };
  // V_END: velocity at the end of the last run, to see what the user changed
  enum Tensor { STRESS, DSTRESS, V_EVAL, V_END, NTENSOR };

  FixDSPHIntegrate(class LAMMPS *, int, char **);
  ~FixDSPHIntegrate() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void pre_force(int) override {}
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void post_run() override;
  double compute_scalar() override;
  double compute_vector(int) override;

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

  // called by dsph/solid between its passes: rho, S += dt * rate; then
  // D^(1/3) += dt/2 (rate at the old + rate at the new state), capped
  void advance_state();
  void advance_damage(const double *rate_new);

  double *scalar(Scalar s) const;
  double **tensor(Tensor t) const;
  int tensor_cols(Tensor t) const;

  // largest change of D^(1/3) allowed in one step, and a count of the
  // particle-steps where the cap was active (set by the pair style)
  double max_damage_step;
  bigint nlimited_damage;

  // energy dissipated by artificial viscosity since the fix was defined
  // (trapezoidal time integral of the pair style's dissipation rate), all ranks
  double dissipated_energy();
  // energy released from the acting stress by damage increments (fracture
  // dissipation, never decreasing), all ranks
  double fracture_energy();

 private:
  int index_scalar[NSCALAR], index_tensor[NTENSOR];
  int nper_exchange;
  double cfl, rho_lo, rho_hi, dt_max_ratio;
  int auto_dt, eval_valid, warned_dt;
  double dt_stable;
  double ediss_local, efrac_local, power_prev;
  double box_setup;          // largest box edge at the setup of the run
  bigint nopen_local = 0;    // fully damaged particles below the density band
  bigint nlimited_run_start;    // all ranks, at the setup of the current run
  bigint count_limited();
  class PairDSPHSolid *pair;

  void prepare_state();
  double stable_timestep();
  void check_sanity(const char *where);
  void check_runaway();
  std::vector<double> cL_type, vlim2_type;    // per atom type, set at setup
  double box_extent() const;
  void reset_dt_global(double dt);
};

}    // namespace LAMMPS_NS

#endif
#endif
