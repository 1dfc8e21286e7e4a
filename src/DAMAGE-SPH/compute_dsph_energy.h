/* -*- c++ -*- DAMAGE-SPH: compute dsph/energy
   Global energy balance of a group of dsph/solid particles: kinetic,
   elastic strain, gravitational potential energy, energy dissipated by
   artificial viscosity, work of fix dsph/ground, damage fraction, total,
   fracture dissipation, energy absorbed by fix dsph/absorb boundaries.
   All entries are totals (intensive for thermo normalisation). */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(dsph/energy,ComputeDSPHEnergy);
// clang-format on
#else

#ifndef LMP_COMPUTE_DSPH_ENERGY_H
#define LMP_COMPUTE_DSPH_ENERGY_H

#include "compute.h"

#include "dsph_state.h"

namespace DSPH {
struct SolidModel;
}

namespace LAMMPS_NS {

class ComputeDSPHEnergy : public Compute {
 public:
  // vector entries (0-based): c_ID[1] is KINETIC
  enum {
    KINETIC, ELASTIC, GRAVITY, DISSIPATED, GROUND_WORK, DAMAGE_FRACTION, TOTAL, FRACTURE,
    ABSORBED, VISCOUS_GROUP, FRICTION, NVALUES
  };

  ComputeDSPHEnergy(class LAMMPS *, int, char **);
  ~ComputeDSPHEnergy() override;
  void init() override;
  void compute_vector() override;

 private:
  double origin[3];    // reference point of the gravitational potential energy
  class Pair *pair;
  const DSPH::SolidModel *model = nullptr;    // the state's (dsph_model.h)
  class Fix *integrator;    // found by style: its sums by compute_vector()
  DSPHState::View state;

  void lookup();
};

}    // namespace LAMMPS_NS

#endif
#endif
