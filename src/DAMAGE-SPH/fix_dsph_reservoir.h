/* -*- c++ -*- DAMAGE-SPH: fix dsph/reservoir
   The water of a reservoir on a vertical face of a dsph/solid body, as
   Westergaard's added mass and the hydrostatic pressure, lumped onto the
   particles of the face (the fix group). In post_force the normal force of
   each face particle becomes the one that gives it the acceleration of
   particle + added mass:  f_n <- m (f_n - F_h) / (m + M_a),  i.e. the
   hydrostatic force -F_h and the hydrodynamic force -M_a a_n are applied
   with the acceleration a_n of the same step. The fix books the work of the
   hydrostatic force and the kinetic energy 1/2 M_a v_n^2 of the water, so
   that W_ground + W_h = d(KE + E_el + PE) + KE_water + E_dissipated. */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dsph/reservoir,FixDSPHReservoir);
// clang-format on
#else

#ifndef LMP_FIX_DSPH_RESERVOIR_H
#define LMP_FIX_DSPH_RESERVOIR_H

#include "fix.h"

#include "dsph_westergaard.h"

namespace LAMMPS_NS {

class FixDSPHReservoir : public Fix {
 public:
  FixDSPHReservoir(class LAMMPS *, int, char **);
  ~FixDSPHReservoir() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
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
  double memory_usage() override;

 private:
  // model
  double depth, bottom, rho_w, gravity;
  int axis, sign;    // face normal n = sign e_axis, out of the body into the water
  int up;            // axis heights are measured along
  double spacing;    // strip height; < 0: dx of pair dsph/solid (found in init)
  int spacing_given;
  DSPH::Westergaard::Lumping lumping;
  int hydrostatic_on, added_mass_on;
  int reported;

  // per atom: ref[i] = {up coordinate, normal coordinate} (unwrapped) when
  // the atom joined the face; out[i] = {height above the bottom, M_a, F_h,
  // F_d of the last force evaluation}
  double **ref, **out;

  void parse_keyword(int narg, char **arg, int iarg);
  void check_model();
  void report();
  double strip_width() const;
  double height(int i) const;
  double added_mass(int i) const;
  double hydrostatic_force(int i) const;
  void reference(int i);
  double reduce(double local) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
