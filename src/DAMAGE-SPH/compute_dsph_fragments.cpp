// DAMAGE-SPH: compute dsph/fragments -- connected fragments of a damaged body.
//
// Labels: every particle of the group starts with its own atom ID; on each
// rank a union-find over the owned and ghost particles joins the connected
// pairs of a full neighbour list, each local set takes the smallest label of
// its members, the ghosts receive their owners' labels, and this repeats
// until no owned label changes on any rank (labels only decrease, so it
// ends). The connectivity is found once per call; only labels travel.
// Masses: each rank sends (label, count, mass) sums to the rank label %
// nprocs, which owns that label's total, so no rank holds all labels.

#include "compute_dsph_fragments.h"

#include "dsph_model.h"
#include "fix_dsph_state.h"

#include "atom.h"
#include "comm.h"
#include "dsph_args.h"
#include "dsph_compat.h"
#include "error.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <unordered_map>
#include <vector>

using namespace LAMMPS_NS;
using namespace DSPHState;

namespace {
const char *const kCommand = "Compute dsph/fragments";

// one label's particle count and mass, as sent to the rank that owns it
struct LabelSum {
  tagint label;
  bigint count;
  double mass;
};

// disjoint sets over local indices, path halving
struct Sets {
  std::vector<int> parent;
  explicit Sets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i)
  {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(int i, int j)
  {
    i = find(i);
    j = find(j);
    if (i != j) parent[std::max(i, j)] = std::min(i, j);
  }
};
}    // namespace

ComputeDSPHFragments::ComputeDSPHFragments(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "damage_max") == 0) {
      damage_max = DSPHArgs::keyword_number(error, FLERR, kCommand, narg, arg, iarg, "a value");
      // above 1 even fully damaged particles would connect
      if (!(damage_max > 0.0 && damage_max <= 1.0))
        error->all(FLERR, "{}: damage_max must be > 0 and <= 1, got {}", kCommand, arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "cutoff") == 0) {
      cutoff = DSPHArgs::keyword_number(error, FLERR, kCommand, narg, arg, iarg, "a distance");
      if (!(cutoff > 0.0))
        error->all(FLERR, "{}: cutoff must be > 0, got {}", kCommand, arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "{}: unknown keyword '{}' (allowed: damage_max, cutoff)", kCommand,
                 arg[iarg]);
  }

  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;    // counts and masses are totals: thermo_modify norm yes must not divide
  vector = new double[NVALUES];
  for (int k = 0; k < NVALUES; ++k) vector[k] = 0.0;
  peratom_flag = 1;
  size_peratom_cols = 0;
  comm_forward = 2;
}

ComputeDSPHFragments::~ComputeDSPHFragments()
{
  delete[] vector;
  memory->destroy(label);
  memory->destroy(bonds);
  memory->destroy(fragment);
}

void ComputeDSPHFragments::lookup()
{
  if (!state.bind(atom))
    error->all(FLERR, "{} requires pair_style dsph/solid and fix dsph/integrate", kCommand);
  model = FixDSPHState::model_of(modify);
  if (!model)
    error->all(FLERR, "{}: pair_style dsph/solid publishes its materials at the start of a run; "
                      "run 0 first", kCommand);
}

void ComputeDSPHFragments::init()
{
  if (atom->tag_enable == 0) error->all(FLERR, "{} requires atom IDs", kCommand);
  lookup();
  // the neighbour list reaches the pair cutoff (plus skin), not further
  if (cutoff > model->cutoff())
    error->all(FLERR, "{}: cutoff {} is longer than the pair cutoff 2h = {}", kCommand, cutoff,
               model->cutoff());
  DSPHCompat::request_occasional_full_list(this, neighbor, instance_me);
}

void ComputeDSPHFragments::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   per-atom labels: the smallest atom ID of each particle's fragment
------------------------------------------------------------------------- */

void ComputeDSPHFragments::find_fragments()
{
  lookup();    // cheap, and safe against styles replaced since init()
  if (atom->nmax > nmax) {
    memory->destroy(label);
    memory->destroy(bonds);
    memory->destroy(fragment);
    nmax = atom->nmax;
    memory->create(label, nmax, "dsph/fragments:label");
    memory->create(bonds, nmax, "dsph/fragments:bonds");
    memory->create(fragment, nmax, "dsph/fragments:fragment");
    vector_atom = fragment;
  }

  // ghost positions as they are now (between runs atoms may have been moved)
  comm->forward_comm();
  neighbor->build_one(list);

  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask, *type = atom->type;
  const double *damage = state.scalar(DAMAGE);
  for (int i = 0; i < nlocal; ++i) {
    const bool member = (mask[i] & groupbit) && model->handles_type(type[i]);
    label[i] = member ? tag[i] : 0;
    bonds[i] = member && damage[i] < damage_max;
  }
  send_bonds = true;
  DSPHCompat::forward_comm(comm, this);
  send_bonds = false;

  // connectivity: fixed for this call
  const int nall = nlocal + atom->nghost;
  Sets sets(nall);
  double **x = atom->x;
  const double cut = cutoff > 0.0 ? cutoff : model->cutoff(), cutsq = cut * cut;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    if (!bonds[i]) continue;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!bonds[j]) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      if (dx * dx + dy * dy + dz * dz < cutsq) sets.unite(i, j);
    }
  }
  std::vector<int> root(nall);
  for (int i = 0; i < nall; ++i) root[i] = sets.find(i);

  // the smallest label of each local set, until the ranks agree
  std::vector<tagint> smallest(nall);
  while (true) {
    for (int i = 0; i < nall; ++i) smallest[i] = label[i];
    for (int i = 0; i < nall; ++i)
      if (label[i] > 0 && (smallest[root[i]] == 0 || label[i] < smallest[root[i]]))
        smallest[root[i]] = label[i];
    int change = 0;
    for (int i = 0; i < nall; ++i) {
      const tagint l = smallest[root[i]];
      if (label[i] > 0 && l < label[i]) {
        label[i] = l;
        if (i < nlocal) change = 1;
      }
    }
    int anychange = 0;
    MPI_Allreduce(&change, &anychange, 1, MPI_INT, MPI_MAX, world);
    if (!anychange) break;
    DSPHCompat::forward_comm(comm, this);
  }
  for (int i = 0; i < nlocal; ++i) fragment[i] = (double) label[i];
}

void ComputeDSPHFragments::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  find_fragments();
}

/* ----------------------------------------------------------------------
   fragment count and masses: per-label sums gathered on the label's owner
------------------------------------------------------------------------- */

void ComputeDSPHFragments::compute_vector()
{
  invoked_vector = update->ntimestep;
  find_fragments();

  const int nprocs = comm->nprocs;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type;
  std::unordered_map<tagint, LabelSum> local;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (label[i] <= 0) continue;
    LabelSum &s = local[label[i]];
    s.label = label[i];
    s.count += 1;
    s.mass += rmass ? rmass[i] : mass[type[i]];
  }

  std::vector<std::vector<LabelSum>> out(nprocs);
  for (const auto &kv : local) out[kv.first % nprocs].push_back(kv.second);
  std::vector<int> sendcounts(nprocs), recvcounts(nprocs), sdispls(nprocs), rdispls(nprocs);
  std::vector<LabelSum> sendbuf;
  for (int p = 0; p < nprocs; ++p) {
    sdispls[p] = (int) (sendbuf.size() * sizeof(LabelSum));
    sendcounts[p] = (int) (out[p].size() * sizeof(LabelSum));
    sendbuf.insert(sendbuf.end(), out[p].begin(), out[p].end());
  }
  MPI_Alltoall(sendcounts.data(), 1, MPI_INT, recvcounts.data(), 1, MPI_INT, world);
  int nrecv = 0;
  for (int p = 0; p < nprocs; ++p) {
    rdispls[p] = nrecv;
    nrecv += recvcounts[p];
  }
  std::vector<LabelSum> recvbuf(nrecv / sizeof(LabelSum) + 1);
  MPI_Alltoallv(sendbuf.data(), sendcounts.data(), sdispls.data(), MPI_BYTE, recvbuf.data(),
                recvcounts.data(), rdispls.data(), MPI_BYTE, world);

  std::unordered_map<tagint, LabelSum> owned;
  for (int k = 0; k < nrecv / (int) sizeof(LabelSum); ++k) {
    LabelSum &s = owned[recvbuf[k].label];
    s.count += recvbuf[k].count;
    s.mass += recvbuf[k].mass;
  }
  double counts[2] = {0.0, 0.0}, free_mass = 0.0, largest = 0.0;    // fragments, free particles
  for (const auto &kv : owned) {
    if (kv.second.count > 1) {
      counts[0] += 1.0;
      largest = std::max(largest, kv.second.mass);
    } else {
      counts[1] += 1.0;
      free_mass += kv.second.mass;
    }
  }
  double all_counts[2], all_free_mass, all_largest;
  MPI_Allreduce(counts, all_counts, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&free_mass, &all_free_mass, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&largest, &all_largest, 1, MPI_DOUBLE, MPI_MAX, world);
  vector[NFRAGMENTS] = all_counts[0];
  vector[LARGEST_MASS] = all_largest;
  vector[NFREE] = all_counts[1];
  vector[FREE_MASS] = all_free_mass;
}

/* ---------------------------------------------------------------------- */

int ComputeDSPHFragments::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    buf[m++] = ubuf(label[j]).d;
    if (send_bonds) buf[m++] = bonds[j];
  }
  return m;
}

void ComputeDSPHFragments::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    label[i] = (tagint) ubuf(buf[m++]).i;
    if (send_bonds) bonds[i] = (int) buf[m++];
  }
}

double ComputeDSPHFragments::memory_usage()
{
  return (double) nmax * (sizeof(tagint) + sizeof(int) + sizeof(double));
}
