// DAMAGE-SPH: fix DSPH/STATE -- storage, migration and restart of the
// per-particle state and of the running sums.

#include "fix_dsph_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "dsph_compat.h"
#include "dsph_restart.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include <vector>

using namespace LAMMPS_NS;
using namespace DSPHState;

FixDSPHState::FixDSPHState(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 3)
    error->all(FLERR, "Fix DSPH/STATE takes no arguments (it is created by fix dsph/integrate)");

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;

  groups = 0;
  add_group(CORE);    // zeroed: the owned atoms start without a state
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixDSPHState::~FixDSPHState()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  for (int s = 0; s < NSCALAR; ++s)
    if (active((Scalar) s)) atom->remove_custom(state.index((Scalar) s), 1, 0);
  for (int t = 0; t < NTENSOR; ++t)
    if (active((Tensor) t)) atom->remove_custom(state.index((Tensor) t), 1, tensor_cols[t]);
}

// creates the group's custom arrays at the current size, zeroed
void FixDSPHState::add_group(FieldGroup g)
{
  for (int s = 0; s < NSCALAR; ++s) {
    if (scalar_group[s] != g) continue;
    int flag, cols;
    if (atom->find_custom(scalar_names[s], flag, cols) >= 0)
      error->all(FLERR, "Fix DSPH/STATE: custom per-atom property {} exists already",
                 scalar_names[s]);
    const int index = atom->add_custom(scalar_names[s], 1, 0);
    memory->grow(atom->dvector[index], atom->nmax, scalar_names[s]);
    for (int i = 0; i < atom->nmax; ++i) atom->dvector[index][i] = 0.0;
  }
  for (int t = 0; t < NTENSOR; ++t) {
    if (tensor_group[t] != g) continue;
    int flag, cols;
    if (atom->find_custom(tensor_names[t], flag, cols) >= 0)
      error->all(FLERR, "Fix DSPH/STATE: custom per-atom property {} exists already",
                 tensor_names[t]);
    const int index = atom->add_custom(tensor_names[t], 1, tensor_cols[t]);
    memory->grow(atom->darray[index], atom->nmax, tensor_cols[t], tensor_names[t]);
    for (int i = 0; i < atom->nmax; ++i)
      for (int k = 0; k < tensor_cols[t]; ++k) atom->darray[index][i][k] = 0.0;
  }
  groups |= 1u << g;
  state.bind(atom);
  count_exchange();
}

// values per atom that migrate and go to restart files, for the groups
// whose bits are set
static int carried_values(unsigned groups)
{
  int n = 0;
  for (int s = 0; s < NSCALAR; ++s)
    if (((groups >> scalar_group[s]) & 1u) && scalar_carried[s]) ++n;
  for (int t = 0; t < NTENSOR; ++t)
    if (((groups >> tensor_group[t]) & 1u) && tensor_carried[t]) n += tensor_cols[t];
  return n;
}

void FixDSPHState::count_exchange()
{
  nper_exchange = carried_values(groups);
  maxexchange = nper_exchange;
}

void FixDSPHState::enable(FieldGroup g)
{
  if (enabled(g)) return;
  add_group(g);
  if (g == REFERENCE) {
    double **x0 = state.tensor(X0);
    for (int i = 0; i < atom->nlocal; ++i) domain->unmap(atom->x[i], atom->image[i], x0[i]);
  }
}

FixDSPHState *FixDSPHState::of(Modify *modify)
{
  return dynamic_cast<FixDSPHState *>(DSPHCompat::find_fix_by_id(modify, fix_id));
}

/* ---------------------------------------------------------------------- */

void FixDSPHState::grow_arrays(int nmax)
{
  for (int s = 0; s < NSCALAR; ++s)
    if (active((Scalar) s))
      memory->grow(atom->dvector[state.index((Scalar) s)], nmax, scalar_names[s]);
  for (int t = 0; t < NTENSOR; ++t)
    if (active((Tensor) t))
      memory->grow(atom->darray[state.index((Tensor) t)], nmax, tensor_cols[t], tensor_names[t]);
}

void FixDSPHState::copy_arrays(int i, int j, int)
{
  for (int s = 0; s < NSCALAR; ++s)
    if (active((Scalar) s)) state.scalar((Scalar) s)[j] = state.scalar((Scalar) s)[i];
  for (int t = 0; t < NTENSOR; ++t) {
    if (!active((Tensor) t)) continue;
    double **a = state.tensor((Tensor) t);
    for (int k = 0; k < tensor_cols[t]; ++k) a[j][k] = a[i][k];
  }
}

void FixDSPHState::set_arrays(int i)
{
  for (int s = 0; s < NSCALAR; ++s)
    if (active((Scalar) s)) state.scalar((Scalar) s)[i] = 0.0;
  for (int t = 0; t < NTENSOR; ++t) {
    if (!active((Tensor) t)) continue;
    double **a = state.tensor((Tensor) t);
    for (int k = 0; k < tensor_cols[t]; ++k) a[i][k] = 0.0;
  }
}

int FixDSPHState::pack_exchange(int i, double *buf)
{
  int m = 0;
  for (int s = 0; s < NSCALAR; ++s)
    if (active((Scalar) s) && scalar_carried[s]) buf[m++] = state.scalar((Scalar) s)[i];
  for (int t = 0; t < NTENSOR; ++t)
    if (active((Tensor) t) && tensor_carried[t]) {
      double **a = state.tensor((Tensor) t);
      for (int k = 0; k < tensor_cols[t]; ++k) buf[m++] = a[i][k];
    }
  return m;
}

int FixDSPHState::unpack_exchange(int i, double *buf)
{
  set_arrays(i);
  int m = 0;
  for (int s = 0; s < NSCALAR; ++s)
    if (active((Scalar) s) && scalar_carried[s]) state.scalar((Scalar) s)[i] = buf[m++];
  for (int t = 0; t < NTENSOR; ++t)
    if (active((Tensor) t) && tensor_carried[t]) {
      double **a = state.tensor((Tensor) t);
      for (int k = 0; k < tensor_cols[t]; ++k) a[i][k] = buf[m++];
    }
  return m;
}

int FixDSPHState::pack_restart(int i, double *buf)
{
  buf[0] = nper_exchange + 1;
  pack_exchange(i, buf + 1);
  // a restart file is a continuation point: its velocity is the one to
  // compare with when it is read (it may be written in the middle of a run)
  int m = 1;
  for (int s = 0; s < NSCALAR; ++s)
    if (active((Scalar) s) && scalar_carried[s]) ++m;
  for (int t = 0; t < NTENSOR; ++t) {
    if (!active((Tensor) t) || !tensor_carried[t]) continue;
    if (t == V_END)
      for (int k = 0; k < 3; ++k) buf[m + k] = atom->v[i][k];
    m += tensor_cols[t];
  }
  return nper_exchange + 1;
}

void FixDSPHState::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; ++i) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != nper_exchange + 1)
    error->one(FLERR, "Fix DSPH/STATE: per-atom restart data has {} values, expected {}",
               static_cast<int>(extra[nlocal][m]) - 1, nper_exchange);
  unpack_exchange(nlocal, &extra[nlocal][m + 1]);
}

int FixDSPHState::size_restart(int)
{
  return nper_exchange + 1;
}

int FixDSPHState::maxsize_restart()
{
  return nper_exchange + 1;
}

// format check of the global record: 4000 plus the per-atom size of the
// core (the record holds the simulated time, the groups in use and each
// rank's partial sums)
static double restart_format()
{
  return 4000.0 + carried_values(1u << CORE);
}

void FixDSPHState::write_restart(FILE *fp)
{
  const double part[4] = {(double) nlimited_damage, ediss_local, efrac_local, efric_local};
  double total[4];
  MPI_Allreduce(part, total, 4, MPI_DOUBLE, MPI_SUM, world);
  const std::vector<double> parts = DSPHRestart::gather_partials(world, part, 4);
  if (comm->me == 0) {
    // read_restart of LAMMPS 29Sep2021 starts the simulated time at 0
    const double time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
    std::vector<double> list = {(double) eval_valid, total[0], restart_format(), total[1],
                                total[2], time, total[3], (double) groups};
    list.insert(list.end(), parts.begin(), parts.end());
    int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

// called before unpack_restart: the groups of the file are added first, so
// that the per-atom records have the size of this fix's
void FixDSPHState::restart(char *buf)
{
  auto *list = (double *) buf;
  if (list[2] != restart_format())
    error->all(FLERR, "Fix DSPH/STATE: restart file was written by an incompatible version");
  const auto file_groups = static_cast<unsigned>(list[7]);
  for (int g = 0; g < NFIELDGROUP; ++g)
    if ((file_groups >> g) & 1u) enable((FieldGroup) g);
  eval_valid = static_cast<int>(list[0]);
  const double totals[4] = {list[1], list[3], list[4], list[6]};
  double part[4];
  DSPHRestart::restore_partials(world, list + 8, 4, totals, part);
  nlimited_damage = static_cast<bigint>(part[0]);
  ediss_local = part[1];
  efrac_local = part[2];
  efric_local = part[3];
  update->atime = list[5];
  update->atimestep = update->ntimestep;
}

double FixDSPHState::memory_usage()
{
  int n = 0;
  for (int s = 0; s < NSCALAR; ++s)
    if (active((Scalar) s)) ++n;
  for (int t = 0; t < NTENSOR; ++t)
    if (active((Tensor) t)) n += tensor_cols[t];
  return (double) atom->nmax * n * sizeof(double);
}
