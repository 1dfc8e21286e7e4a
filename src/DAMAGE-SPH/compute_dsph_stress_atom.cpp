// DAMAGE-SPH: compute dsph/stress/atom -- columns: pressure, von Mises,
// maximum principal stress, sxx syy szz sxy sxz syz, damage.

#include "compute_dsph_stress_atom.h"

#include "dsph_state.h"
#include "dsph_model.h"
#include "fix_dsph_state.h"

#include "atom.h"
#include "dsph_args.h"
#include "dsph_compat.h"
#include "dsph_elastic.h"
#include "dsph_principal.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

ComputeDSPHStressAtom::ComputeDSPHStressAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), damaged(1), values(nullptr), pair(nullptr),
    integrator(nullptr)
{
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "stress") != 0)
      error->all(FLERR, "Compute dsph/stress/atom: unknown keyword '{}' (allowed: stress)", arg[iarg]);
    damaged = DSPHArgs::keyword_choice(error, FLERR, "Compute dsph/stress/atom", narg, arg, iarg,
                                       {"damaged", "undamaged"}) == 0;
  }
  peratom_flag = 1;
  size_peratom_cols = NCOLS;
}

ComputeDSPHStressAtom::~ComputeDSPHStressAtom()
{
  memory->destroy(values);
}

void ComputeDSPHStressAtom::init()
{
  pair = force->pair_match("dsph/solid", 0);
  if (!pair) error->all(FLERR, "Compute dsph/stress/atom requires pair_style dsph/solid");
  integrator = DSPHCompat::find_fix_by_style(modify, "dsph/integrate");
  if (!integrator) error->all(FLERR, "Compute dsph/stress/atom requires fix dsph/integrate");
  if (!state.bind(atom))
    error->all(FLERR, "Compute dsph/stress/atom: the per-particle state of dsph/solid is missing");
  model = FixDSPHState::model_of(modify);
  if (!model)
    error->all(FLERR, "Compute dsph/stress/atom: pair_style dsph/solid publishes its materials "
                      "at the start of a run; run 0 first");
}

void ComputeDSPHStressAtom::compute_peratom()
{
  // defined after the last run and read through the library interface
  // (python/dsph.py): init() has not run yet
  if (!pair || !integrator) init();
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(values);
    nmax = atom->nmax;
    memory->create(values, nmax, NCOLS, "dsph/stress/atom:values");
    array_atom = values;
  }
  double *rho = state.scalar(DSPHState::RHO), *D = state.scalar(DSPHState::DAMAGE);
  double **S = state.tensor(DSPHState::STRESS), **Sr = state.tensor(DSPHState::RUBBLE);
  const DSPH::DamagedStress dmodel = model->damaged_stress;
  int *mask = atom->mask, *type = atom->type;
  for (int i = 0; i < atom->nlocal; ++i) {
    for (int k = 0; k < NCOLS; ++k) values[i][k] = 0.0;
    if (!(mask[i] & groupbit) || !model->handles_type(type[i]) || rho[i] <= 0.0) continue;
    const DSPH::Material &mat = model->material_of_type(type[i]);
    double sig[6];
    const double P = mat.pressure(rho[i]);
    if (damaged)
      DSPH::acting_stress(dmodel, P, S[i], Sr[i], D[i], sig);
    else
      DSPH::total_stress(P, S[i], sig);
    values[i][PRESSURE] = -(sig[0] + sig[1] + sig[2]) / 3.0;
    values[i][VON_MISES] = DSPH::von_mises(sig);
    values[i][SIGMA_MAX] = DSPH::max_principal(sig);
    for (int k = 0; k < 6; ++k) values[i][SXX + k] = sig[k];
    values[i][DAMAGE] = D[i];
  }
}

double ComputeDSPHStressAtom::memory_usage()
{
  return (double) nmax * NCOLS * sizeof(double);
}
