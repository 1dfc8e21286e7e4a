/* -*- c++ -*- DAMAGE-SPH: names of the per-particle state and a view of it.
   The state lives in named custom per-atom arrays (atom->add_custom), owned
   by the internal fix DSPH/STATE. The pair style, the integrator and the
   computes find them by name here, so none of them includes another's
   header; dump custom d_dsph_rho, d2_dsph_stress[1] ... reads them too. */

#ifndef LMP_DSPH_STATE_H
#define LMP_DSPH_STATE_H

#include "atom.h"
#include "domain.h"

namespace LAMMPS_NS {
namespace DSPHState {

  // V_EVAL: the velocity the rates and the viscosity of the current step are
  // evaluated with (half step); V_END: velocity at the end of the last run,
  // to see what the user changed between runs
  // EVISC: artificial-viscosity dissipation booked to the particle (half of
  // each of its pairs), accumulated; RUBBLE: deviator of the damaged phase
  // (damage_stress degrade), DRUBBLE its rate
  // NREF: formulation total: number of reference neighbours (pairs closer
  // than 2h in the reference configuration), counted at the first force
  // evaluation; X0: the reference position (set with the reference state)
  enum Scalar { RHO, DAMAGE, VOL0, DRHO, DDAMAGE, EPS_EFF, EPS_MIN, EVISC, NREF, NSCALAR };
  enum Tensor { STRESS, DSTRESS, V_EVAL, V_END, RUBBLE, DRUBBLE, X0, NTENSOR };

  constexpr const char *scalar_names[NSCALAR] = {"dsph_rho",     "dsph_damage",  "dsph_vol0",
                                                 "dsph_drho",    "dsph_ddamage", "dsph_eps_eff",
                                                 "dsph_eps_min", "dsph_evisc",   "dsph_nref"};
  // which values move with an atom between ranks and into restart files:
  // drho and eps_eff are recomputed every step; ddamage is the start rate of
  // the next trapezoidal damage step and must travel along
  constexpr bool scalar_carried[NSCALAR] = {true, true, true, false, true, false, true, true, true};
  constexpr const char *tensor_names[NTENSOR] = {"dsph_stress", "dsph_dstress", "dsph_v_eval",
                                                 "dsph_v_end", "dsph_rubble", "dsph_drubble",
                                                 "dsph_x0"};
  constexpr int tensor_cols[NTENSOR] = {6, 6, 3, 3, 6, 6, 3};
  constexpr bool tensor_carried[NTENSOR] = {true, false, true, true, true, false, true};

  // which arrays exist: CORE always; REFERENCE (X0, NREF) only once pair
  // style dsph/solid formulation total has been used (32 bytes per particle
  // that the rate formulations never read)
  enum FieldGroup { CORE, REFERENCE, NFIELDGROUP };
  constexpr FieldGroup scalar_group[NSCALAR] = {CORE, CORE, CORE, CORE, CORE,
                                                CORE, CORE, CORE, REFERENCE};
  constexpr FieldGroup tensor_group[NTENSOR] = {CORE, CORE, CORE, CORE, CORE, CORE, REFERENCE};

  // ID of the fix that owns the arrays
  constexpr const char *fix_id = "DSPH_STATE";

  // indices of the arrays in atom->dvector / atom->darray; the pointers
  // themselves change whenever the arrays grow, so they are fetched per use
  class View {
   public:
    // false if any array of the core is missing or has another shape; the
    // arrays of an optional group are bound where they exist
    bool bind(Atom *atom)
    {
      atom_ = atom;
      bool ok = true;
      for (int s = 0; s < NSCALAR; ++s) {
        int flag = -1, cols = -1;
        iscalar_[s] = atom->find_custom(scalar_names[s], flag, cols);
        const bool found = iscalar_[s] >= 0 && flag == 1 && cols == 0;
        if (!found) iscalar_[s] = -1;
        if (scalar_group[s] == CORE) ok = ok && found;
      }
      for (int t = 0; t < NTENSOR; ++t) {
        int flag = -1, cols = -1;
        itensor_[t] = atom->find_custom(tensor_names[t], flag, cols);
        const bool found = itensor_[t] >= 0 && flag == 1 && cols == tensor_cols[t];
        if (!found) itensor_[t] = -1;
        if (tensor_group[t] == CORE) ok = ok && found;
      }
      bound_ = ok;
      return ok;
    }
    bool has(Scalar s) const { return iscalar_[s] >= 0; }
    bool has(Tensor t) const { return itensor_[t] >= 0; }
    bool bound() const { return bound_; }
    double *scalar(Scalar s) const { return atom_->dvector[iscalar_[s]]; }
    double **tensor(Tensor t) const { return atom_->darray[itensor_[t]]; }
    int index(Scalar s) const { return iscalar_[s]; }
    int index(Tensor t) const { return itensor_[t]; }

   private:
    Atom *atom_ = nullptr;
    bool bound_ = false;
    int iscalar_[NSCALAR] = {};
    int itensor_[NTENSOR] = {};
  };

  // v_eval as sent to a ghost: periodic images in a box deformed with
  // 'remap v' move with the box
  class GhostVelocity {
   public:
    GhostVelocity(const Domain *domain, const int *mask, int pbc_flag, const int *pbc) :
        mask_(mask), groupbit_(domain->deform_groupbit), d3_(domain->dimension == 3),
        vremap_(pbc_flag && domain->deform_vremap)
    {
      if (vremap_) {
        const double *hr = domain->h_rate;
        dv_[0] = pbc[0] * hr[0] + pbc[5] * hr[5] + pbc[4] * hr[4];
        dv_[1] = pbc[1] * hr[1] + pbc[3] * hr[3];
        dv_[2] = pbc[2] * hr[2];
      }
    }
    // writes 2 (2D) or 3 values, returns their number
    int pack(const double *ve, int j, double *buf) const
    {
      const bool shift = vremap_ && (mask_[j] & groupbit_);
      buf[0] = ve[0] + (shift ? dv_[0] : 0.0);
      buf[1] = ve[1] + (shift ? dv_[1] : 0.0);
      if (!d3_) return 2;
      buf[2] = ve[2] + (shift ? dv_[2] : 0.0);
      return 3;
    }

   private:
    const int *mask_;
    int groupbit_;
    bool d3_, vremap_;
    double dv_[3] = {0.0, 0.0, 0.0};
  };

}    // namespace DSPHState
}    // namespace LAMMPS_NS

#endif
