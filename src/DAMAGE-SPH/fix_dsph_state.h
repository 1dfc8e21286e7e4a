/* -*- c++ -*- DAMAGE-SPH: fix DSPH/STATE (internal)
   Owns everything of a dsph/solid simulation that outlives one integrator:
   the per-particle state as named custom per-atom arrays (dsph_state.h),
   their migration between ranks and their restart record, and the running
   sums that restart files continue (dissipated and fracture energy, damage
   cap count). fix dsph/integrate creates it with ID DSPH_STATE when none
   exists and leaves it behind when it is deleted, so 'unfix' and 'fix'
   again (to change cfl, say) continue the same state. 'unfix DSPH_STATE'
   discards the state. It also holds the model (materials per type and the
   discretisation, dsph_model.h) that pair_style dsph/solid publishes at
   each init, which every other DAMAGE-SPH style reads. */

#ifdef FIX_CLASS
// clang-format off
FixStyle(DSPH/STATE,FixDSPHState);
// clang-format on
#else

#ifndef LMP_FIX_DSPH_STATE_H
#define LMP_FIX_DSPH_STATE_H

#include "fix.h"

#include "dsph_model.h"
#include "dsph_state.h"

namespace LAMMPS_NS {

class FixDSPHState : public Fix {
 public:
  FixDSPHState(class LAMMPS *, int, char **);
  ~FixDSPHState() override;
  int setmask() override { return 0; }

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

  const DSPHState::View &view() const { return state; }
  // adds the arrays of an optional group (all ranks, collectively: the
  // exchange and restart sizes change with it); the reference position of
  // group REFERENCE starts as the current unwrapped position
  void enable(DSPHState::FieldGroup);
  bool enabled(DSPHState::FieldGroup g) const { return (groups >> g) & 1u; }
  // the state fix (ID DSPHState::fix_id), or nullptr
  static FixDSPHState *of(class Modify *modify);
  // its model once pair_style dsph/solid has published one, or nullptr
  static const DSPH::SolidModel *model_of(class Modify *modify)
  {
    FixDSPHState *s = of(modify);
    return (s && s->model.set()) ? &s->model : nullptr;
  }

  // the model of the last init of pair_style dsph/solid (set() is false
  // before that)
  DSPH::SolidModel model;

  // what the ghosts hold, for the forward communications of the rate and
  // the force pass: rho, S, D (and S_r) as sent at step state_sent_step
  // to the ghosts of neighbour build state_sent_build; veval_sent: the
  // rate pass of this step has sent v_eval (the force pass resets it)
  bigint state_sent_step = -1, state_sent_build = -1;
  bool veval_sent = false;

  // this rank's partial sums; the totals are MPI sums over the ranks
  double ediss_local = 0.0;    // artificial-viscosity dissipation
  double efrac_local = 0.0;    // energy released by damage increments
  double efric_local = 0.0;    // friction of the damaged phase (damage_stress degrade)
  bigint nlimited_damage = 0;  // particle-steps where the damage cap acted
  // set once a step has completed: the stored half-step velocities are valid
  int eval_valid = 0;

 private:
  DSPHState::View state;
  unsigned groups;    // bit g: group g's arrays exist
  int nper_exchange;
  bool active(DSPHState::Scalar s) const { return enabled(DSPHState::scalar_group[s]); }
  bool active(DSPHState::Tensor t) const { return enabled(DSPHState::tensor_group[t]); }
  void add_group(DSPHState::FieldGroup);
  void count_exchange();
};

}    // namespace LAMMPS_NS

#endif
#endif
