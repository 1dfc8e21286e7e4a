// DAMAGE-SPH: compute dsph/energy -- energy balance and damage fraction.
//
//   [1] KE   = sum_g 1/2 m v^2
//   [2] Eel  = sum_g V psi(sigma_d),  V = m/rho: energy of the acting stress
//              sigma_d (tensile principal values scaled by 1 - D), with
//              psi = P_d^2/(2K) + S_d:S_d/(4G); undamaged: P = K (rho/rho0 - 1), S
//   [3] PE   = - sum_fixgravity sum_{g and fix group} m g.(x_unwrapped - origin)
//   [4] Ediss: energy dissipated by artificial viscosity and the dissipative
//              artificial stress (whole system,
//              from fix dsph/integrate)
//   [5] Wground: sum of compute_scalar() of all fix dsph/ground
//   [6] Dfrac = sum_g V0 D / sum_g V0
//   [7] KE + Eel + PE
//   [8] Efrac: energy released by damage (whole system, from fix
//              dsph/integrate)
//   [9] Eabs: sum of compute_scalar() of all fix dsph/absorb, the energy the
//              absorbing boundaries took out of the body;
//  [10] Evisc_g: artificial-viscosity dissipation booked to the group's
//              particles (half of each pair's), accumulated
//  [11] Efric: friction of the damaged phase (damage_stress degrade; whole
//              system, from fix dsph/integrate);
//              W = d[7] + [4] + [8] + [9] + [11] up to the scheme's residual
// (sum_g: over the owned atoms of the compute group, then over ranks)

#include "compute_dsph_energy.h"

#include "dsph_state.h"
#include "dsph_model.h"
#include "fix_dsph_state.h"

#include "atom.h"
#include "domain.h"
#include "dsph_args.h"
#include "dsph_compat.h"
#include "dsph_damaged_stress.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {
// fix gravity and its accelerated variants (gravity/omp, gravity/kk, ...)
bool is_gravity_style(const char *style)
{
  return strcmp(style, "gravity") == 0 || strncmp(style, "gravity/", 8) == 0;
}
}    // namespace

ComputeDSPHEnergy::ComputeDSPHEnergy(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), integrator(nullptr)
{
  origin[0] = origin[1] = origin[2] = 0.0;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "origin") == 0) {
      if (iarg + 4 > narg)
        error->all(FLERR, "Compute dsph/energy: keyword origin needs three values (x y z)");
      static const char *const names[3] = {"origin x", "origin y", "origin z"};
      for (int k = 0; k < 3; ++k)
        origin[k] = DSPHArgs::number(error, FLERR, "Compute dsph/energy", names[k], arg[iarg + 1 + k]);
      iarg += 4;
    } else
      error->all(FLERR, "Compute dsph/energy: unknown keyword '{}' (allowed: origin)", arg[iarg]);
  }

  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;    // every entry is already a total: thermo_modify norm yes must not divide
  vector = new double[NVALUES];
  for (int k = 0; k < NVALUES; ++k) vector[k] = 0.0;
}

ComputeDSPHEnergy::~ComputeDSPHEnergy()
{
  delete[] vector;
}

void ComputeDSPHEnergy::lookup()
{
  pair = force->pair_match("dsph/solid", 0);
  if (!pair) error->all(FLERR, "Compute dsph/energy requires pair_style dsph/solid");
  integrator =
      DSPHCompat::find_fix_by_style(modify, "dsph/integrate");
  if (!integrator) error->all(FLERR, "Compute dsph/energy requires fix dsph/integrate");
  if (!state.bind(atom))
    error->all(FLERR, "Compute dsph/energy: the per-particle state of dsph/solid is missing");
  model = FixDSPHState::model_of(modify);
  if (!model)
    error->all(FLERR, "Compute dsph/energy: pair_style dsph/solid publishes its materials at the "
                      "start of a run; run 0 first");
}

void ComputeDSPHEnergy::init()
{
  lookup();
  for (Fix *fix : DSPHCompat::fix_list(modify)) {
    if (!is_gravity_style(fix->style)) continue;
    int dim = 0;
    if (!fix->extract("gvec", dim) || dim != 1)
      error->all(FLERR,
                 "Compute dsph/energy: fix {} (style {}) does not provide its gravity vector "
                 "(extract \"gvec\")", fix->id, fix->style);
  }
}

void ComputeDSPHEnergy::compute_vector()
{
  invoked_vector = update->ntimestep;
  lookup();    // cheap, and safe against styles replaced since init()

  // gravity fixes: acceleration vector and group, as they are now (a
  // variable-driven fix gravity updates its vector every step)
  struct Gravity {
    double g[3];
    int groupbit;
  };
  std::vector<Gravity> grav;
  for (Fix *fix : DSPHCompat::fix_list(modify)) {
    if (!is_gravity_style(fix->style)) continue;
    int dim = 0;
    auto *gvec = static_cast<double *>(fix->extract("gvec", dim));
    if (!gvec || dim != 1)
      error->all(FLERR, "Compute dsph/energy: fix {} (style {}) does not provide its gravity vector",
                 fix->id, fix->style);
    Gravity one;
    for (int k = 0; k < 3; ++k) one.g[k] = gvec[k];
    one.groupbit = fix->groupbit;
    grav.push_back(one);
  }

  double **x = atom->x, **v = atom->v;
  double *rmass = atom->rmass, *mass = atom->mass;
  int *type = atom->type, *mask = atom->mask;
  imageint *image = atom->image;
  const double *rho = state.scalar(DSPHState::RHO);
  const double *D = state.scalar(DSPHState::DAMAGE);
  const double *vol0 = state.scalar(DSPHState::VOL0);
  const double *evisc = state.scalar(DSPHState::EVISC);
  double **S = state.tensor(DSPHState::STRESS), **Sr = state.tensor(DSPHState::RUBBLE);
  const DSPH::DamagedStress dmodel = model->damaged_stress;

  // local sums: KE, Eel, PE, sum V0 D, sum V0, viscous dissipation
  double local[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    local[0] += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);

    if (!grav.empty()) {
      double xu[3];
      domain->unmap(x[i], image[i], xu);
      for (const Gravity &gr : grav)
        if (mask[i] & gr.groupbit)
          for (int k = 0; k < 3; ++k) local[2] -= m * gr.g[k] * (xu[k] - origin[k]);
    }

    // particles of a NULL-mapped type, or not yet given a state, have no
    // elastic energy or damage
    if (!model->handles_type(type[i]) || rho[i] <= 0.0) continue;
    const DSPH::Material &mat = model->material_of_type(type[i]);
    local[1] += (m / rho[i]) *
        DSPH::acting_energy_density(dmodel, mat.pressure(rho[i]), S[i], Sr[i], D[i], mat.K, mat.G);
    local[3] += vol0[i] * D[i];
    local[4] += vol0[i];
    local[5] += evisc[i];
  }
  double all[6];
  MPI_Allreduce(local, all, 6, MPI_DOUBLE, MPI_SUM, world);

  double ground = 0.0, absorbed = 0.0;
  for (Fix *fix : DSPHCompat::fix_list(modify)) {
    if (strcmp(fix->style, "dsph/ground") == 0 && fix->scalar_flag) ground += fix->compute_scalar();
    if (strcmp(fix->style, "dsph/absorb") == 0 && fix->scalar_flag)
      absorbed += fix->compute_scalar();
  }

  vector[KINETIC] = all[0] * force->mvv2e;
  vector[ELASTIC] = all[1];
  vector[GRAVITY] = all[2];
  vector[DISSIPATED] = integrator->compute_vector(3);
  vector[GROUND_WORK] = ground;
  vector[DAMAGE_FRACTION] = (all[4] > 0.0) ? all[3] / all[4] : 0.0;
  vector[TOTAL] = vector[KINETIC] + vector[ELASTIC] + vector[GRAVITY];
  vector[FRACTURE] = integrator->compute_vector(4);
  vector[ABSORBED] = absorbed;
  vector[VISCOUS_GROUP] = all[5];
  vector[FRICTION] = integrator->compute_vector(6);
}
