/* -*- c++ -*- DAMAGE-SPH: fix dsph/absorb
   Absorbing (non-reflecting) boundary of Lysmer and Kuhlemeyer (1969) on a
   boundary layer of dsph/solid particles: dashpots normal and tangential to
   the boundary, with the tractions
     sigma_n = -rho c_p (v_n - v_ref,n),  tau = -rho c_s (v_t - v_ref,t),
   times the area each particle represents, applied as forces in
   post_force. v_ref is zero or the ground velocity of a fix dsph/ground.
   The energy the boundary takes out of the body is booked so that
     W_ground = d(KE + E_elastic + PE) + E_dissipated + E_fracture + E_absorbed
   closes (compute dsph/energy, element 9). */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dsph/absorb,FixDSPHAbsorb);
// clang-format on
#else

#ifndef LMP_FIX_DSPH_ABSORB_H
#define LMP_FIX_DSPH_ABSORB_H

#include "fix.h"

#include "dsph_state.h"

#include <string>
#include <vector>

namespace DSPH {
struct SolidModel;
}

namespace LAMMPS_NS {

class FixDSPHAbsorb : public Fix {
 public:
  FixDSPHAbsorb(class LAMMPS *, int, char **);
  ~FixDSPHAbsorb() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

 private:
  double normal[3];       // outward unit normal
  double area;            // area per particle (m^2); <= 0: from the particle spacing
  double area_used;       // the one in use (set in init)
  std::string ref_id;     // fix dsph/ground giving v_ref, or empty
  class Fix *ref_fix;
  const DSPH::SolidModel *model = nullptr;    // the state's (dsph_model.h), from init()
  DSPHState::View state;
  std::vector<double> cp_type, cs_type, rho0_type;    // per atom type, set in init

  double **fbound;        // per-atom boundary force of the last post_force
  std::vector<double> vstart;    // velocity at the end of the last step (3 per owned atom)
  double vref[3];         // reference velocity of the last post_force
  double dt_force;        // timestep of the last post_force
  int have_force;         // fbound/vstart are valid for the next initial_integrate
  int logged;             // the parameters have been written to the log

  // this rank's partial sums: absorbed = -int F.v dt, work of the
  // reference motion int F.v_ref dt (dissipated = absorbed + reference)
  double sums_local[2];
  double ftotal[3];       // total boundary force of the last post_force (all ranks)

  void check_group();
  void report();
  void current_vref(double *v);
  void store_start_velocity();
};

}    // namespace LAMMPS_NS

#endif
#endif
