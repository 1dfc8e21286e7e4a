// DAMAGE-SPH: pair_style dsph/solid -- SPH sums over the neighbour list.
// The physics is in the dsph_*.h headers; this file only loops, gathers and
// communicates.

#include "pair_dsph_solid.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "dsph_args.h"
#include "dsph_artificial_stress.h"
#include "dsph_compat.h"
#include "dsph_correction.h"
#include "dsph_damaged_stress.h"
#include "dsph_damage.h"
#include "dsph_elastic.h"
#include "dsph_fracture_energy.h"
#include "dsph_principal.h"
#include "dsph_state.h"
#include "dsph_viscosity.h"
#include "fix_dsph_state.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "potential_file_reader.h"
#include "tokenizer.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

using namespace LAMMPS_NS;
using namespace DSPHState;

static const char *const kCmd = "Pair style dsph/solid";

namespace {
// forward communication: before the force pass the advanced rho, S and D
// (and S_r with damage_stress degrade), v_eval where the rate pass of this
// step did not send it (setup, run 0), and with formulation corrected then
// also the correction B^-T (4 values in 2D, 9 in 3D). In 2D (plane strain)
// the z components v_z, S_xz, S_yz are zero and are not sent.
enum { COMM_VEL, COMM_STATE, COMM_BCORR };
// reverse communication: the viscous forces of the force pass, or the
// kernel moment of the force positions (formulation corrected)
enum { REVERSE_VISC, REVERSE_MOMENT };
// max(v_eval(3), rho + S(6) + D + S_r(6), B^-T(9)); S_r only with
// damage_stress degrade
// formulation total: X0 and V0 (4), P C and F (18)
constexpr int NFORWARD = 18;
// kernel moment(9); formulation total: M, G and the pairs found (19)
constexpr int NREVERSE = 19;
}    // namespace

/* ---------------------------------------------------------------------- */

PairDSPHSolid::PairDSPHSolid(LAMMPS *lmp) :
    Pair(lmp), hfac(1.25), cut_global(0.0), visc_alpha(1.0), visc_beta(1.0),
    // defaults chosen by measurement (doc/validation/damage.md): the shifted
    // artificial stress adds no energy and makes no spurious damage, the
    // degrade model (the model's default) keeps broken material's stress
    // bounded
    art_eps(0.6), art_n(4), art_mode(ART_SHIFTED), nsingular(0), singular_warned(0),
    store(nullptr), nmax(0), tl_found(nullptr),
    hourglass(0.0), tl_missing(0), pmass(nullptr), pvol(nullptr), art_active(nullptr),
    art_fref(nullptr), pmat(nullptr), pcL(nullptr), comm_stage(0), reverse_stage(0)
{
  single_enable = 0;
  restartinfo = 0;    // like many-body styles: pair_style and pair_coeff are re-issued
  manybody_flag = 1;
  one_coeff = 1;
  comm_forward = NFORWARD;
  comm_reverse = NREVERSE;
  // compute pair dsph/solid: [1] particles that kept the plain gradient
  // (kernel moment not invertible) in the last force pass
  nextra = 1;
  pvector = new double[nextra];
  pvector[0] = 0.0;
}

PairDSPHSolid::~PairDSPHSolid()
{
  destroy_work();
  delete[] pvector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);    // map and elements belong to Pair
  }
}

void PairDSPHSolid::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 1; i <= n; ++i)
    for (int j = i; j <= n; ++j) setflag[i][j] = 0;
  map = new int[n + 1];
  for (int i = 0; i <= n; ++i) map[i] = -1;
}

/* ----------------------------------------------------------------------
   pair_style dsph/solid dx keyword value ...
------------------------------------------------------------------------- */

void PairDSPHSolid::settings(int narg, char **arg)
{
  if (narg < 1)
    error->all(FLERR, "Illegal pair_style dsph/solid command: expected 'pair_style dsph/solid "
                      "dx [hfac eta] [kernel cubic|wendland] [visc alpha beta|off] "
                      "[artstress eps n [standard|dissipative|shifted]|off] [vgrad plain|adjoint|corrected] "
                      "[formulation plain|corrected|total] [hourglass alpha] "
                      "[neigh half|full] [flaws seed|off] [damage_stress principal|degrade]'");
  model.dx = DSPHArgs::number(error, FLERR, kCmd, "dx", arg[0]);
  if (model.dx <= 0.0)
    error->all(FLERR, "Pair style dsph/solid: particle spacing dx must be > 0, got {}", model.dx);
  int vgrad_given = -1;
  bool hourglass_given = false;
  visc_given = art_given = false;
  for (int iarg = 1; iarg < narg;) {
    if (strcmp(arg[iarg], "visc") == 0) visc_given = true;
    if (strcmp(arg[iarg], "artstress") == 0) art_given = true;
    if (strcmp(arg[iarg], "hourglass") == 0) hourglass_given = true;
    iarg = parse_keyword(narg, arg, iarg, vgrad_given);
  }
  if (model.formulation_total) settings_total(vgrad_given);
  else if (hourglass_given)
    error->all(FLERR, "Pair style dsph/solid: keyword hourglass is only used with formulation "
                      "total (got formulation {})",
               model.formulation_corrected ? "corrected" : "plain");

  // the corrected formulation is built on the corrected velocity gradient
  const bool form_corrected = model.formulation_corrected;
  if (form_corrected && vgrad_given == (int) DSPH::VelocityGradient::Plain)
    error->all(FLERR, "Pair style dsph/solid: formulation corrected uses the corrected velocity "
                      "gradient; it cannot be combined with vgrad plain (leave vgrad out, or "
                      "use vgrad corrected)");
  if (form_corrected && model.vgrad == DSPH::VelocityGradient::Adjoint)
    error->all(FLERR, "Pair style dsph/solid: formulation corrected has its own (corrected) velocity "
                      "gradient; it cannot be combined with vgrad adjoint");
  model.h = hfac * model.dx;
  cut_global = model.cutoff();
}

// formulation total has its own stress and no rate pass: the velocity
// gradient options, the artificial viscosity and the artificial stress of
// the current-configuration forms do not apply; given explicitly (other
// than off or plain) they are an error, left out they are off
void PairDSPHSolid::settings_total(int vgrad_given)
{
  if (vgrad_given >= 0 && vgrad_given != (int) DSPH::VelocityGradient::Plain)
    error->all(FLERR, "Pair style dsph/solid: formulation total computes the deformation "
                      "gradient from the reference configuration; vgrad {} does not apply "
                      "(leave vgrad out)",
               vgrad_given == (int) DSPH::VelocityGradient::Adjoint ? "adjoint" : "corrected");
  if (visc_given && (visc_alpha > 0.0 || visc_beta > 0.0))
    error->all(FLERR, "Pair style dsph/solid: formulation total has no artificial viscosity "
                      "(its zero-energy modes are held by the hourglass term); use visc off "
                      "or leave visc out");
  if (art_given && art_eps > 0.0)
    error->all(FLERR, "Pair style dsph/solid: formulation total has no tensile instability and "
                      "no artificial stress; use artstress off or leave artstress out");
  visc_alpha = visc_beta = 0.0;
  art_eps = 0.0;
}

// one keyword of pair_style at arg[iarg] and its values; returns the index
// of the next keyword
int PairDSPHSolid::parse_keyword(int narg, char **arg, int iarg, int &vgrad_given)
{
  using namespace DSPHArgs;
  const std::string kw = arg[iarg];
  if (kw == "hfac") {
    hfac = keyword_number(error, FLERR, kCmd, narg, arg, iarg, "a value (h/dx)");
    if (hfac < 0.8 || hfac > 3.0)
      error->all(FLERR, "Pair style dsph/solid: hfac (h/dx) must be in [0.8, 3], got {}", hfac);
  } else if (kw == "kernel") {
    need(error, FLERR, kCmd, narg, arg, iarg, 1, "cubic or wendland");
    const std::string k = arg[iarg + 1];
    if (k != "cubic" && k != "wendland")
      error->all(FLERR, "Pair style dsph/solid: unknown kernel '{}' (allowed: cubic, wendland)", k);
    model.kernel = (k == "cubic") ? DSPH::KernelType::CubicSpline : DSPH::KernelType::WendlandC2;
  } else if (kw == "visc") {
    return parse_visc(narg, arg, iarg);
  } else if (kw == "artstress") {
    return parse_artstress(narg, arg, iarg);
  } else if (kw == "vgrad") {
    const int k = keyword_choice(error, FLERR, kCmd, narg, arg, iarg, {"plain", "adjoint", "corrected"});
    model.vgrad = (k == 2) ? DSPH::VelocityGradient::Corrected
        : (k == 1)         ? DSPH::VelocityGradient::Adjoint
                           : DSPH::VelocityGradient::Plain;
    vgrad_given = (int) model.vgrad;
  } else if (kw == "formulation") {
    const int k = keyword_choice(error, FLERR, kCmd, narg, arg, iarg, {"plain", "corrected", "total"});
    model.formulation_corrected = k == 1;
    model.formulation_total = k == 2;
  } else if (kw == "hourglass") {
    hourglass = keyword_number(error, FLERR, kCmd, narg, arg, iarg, "a value (alpha >= 0)");
    if (!(hourglass >= 0.0) || hourglass > 100.0)
      error->all(FLERR, "Pair style dsph/solid: hourglass alpha must be in [0, 100], got {}",
                 arg[iarg + 1]);
  } else if (kw == "neigh") {
    model.full_list = keyword_choice(error, FLERR, kCmd, narg, arg, iarg, {"half", "full"});
  } else if (kw == "flaws") {
    need(error, FLERR, kCmd, narg, arg, iarg, 1, "a random seed > 0, or off");
    if (strcmp(arg[iarg + 1], "off") == 0) {
      model.flaws_seed = 0;
    } else {
      const bigint seed =
          integer(error, FLERR, kCmd, "flaws seed", arg[iarg + 1], LLONG_MIN, LLONG_MAX);
      if (seed <= 0)
        error->all(FLERR, "Pair style dsph/solid: flaws seed must be > 0, got {}", arg[iarg + 1]);
      model.flaws_seed = (std::uint64_t) seed;
    }
  } else if (kw == "damage_stress") {
    model.damaged_stress = keyword_choice(error, FLERR, kCmd, narg, arg, iarg, {"principal", "degrade"})
        ? DSPH::DamagedStress::Degrade
        : DSPH::DamagedStress::Principal;
  } else
    error->all(FLERR,
               "Pair style dsph/solid: unknown keyword '{}' (allowed: hfac, kernel, visc, "
               "artstress, vgrad, formulation, hourglass, neigh, flaws, damage_stress; after "
               "artstress eps n the form standard, dissipative or shifted)", kw);
  return iarg + 2;
}

int PairDSPHSolid::parse_visc(int narg, char **arg, int iarg)
{
  DSPHArgs::need(error, FLERR, kCmd, narg, arg, iarg, 1, "alpha beta, or off");
  if (strcmp(arg[iarg + 1], "off") == 0) {
    visc_alpha = visc_beta = 0.0;
    return iarg + 2;
  }
  DSPHArgs::need(error, FLERR, kCmd, narg, arg, iarg, 2, "alpha beta, or off");
  visc_alpha = DSPHArgs::number(error, FLERR, kCmd, "visc alpha", arg[iarg + 1]);
  visc_beta = DSPHArgs::number(error, FLERR, kCmd, "visc beta", arg[iarg + 2]);
  if (visc_alpha < 0.0 || visc_beta < 0.0)
    error->all(FLERR, "Pair style dsph/solid: visc alpha and beta must be >= 0, got {} {}",
               visc_alpha, visc_beta);
  return iarg + 3;
}

int PairDSPHSolid::parse_artstress(int narg, char **arg, int iarg)
{
  DSPHArgs::need(error, FLERR, kCmd, narg, arg, iarg, 1, "eps n, or off");
  if (strcmp(arg[iarg + 1], "off") == 0) {
    art_eps = 0.0;
    return iarg + 2;
  }
  DSPHArgs::need(error, FLERR, kCmd, narg, arg, iarg, 2, "eps n, or off");
  art_eps = DSPHArgs::number(error, FLERR, kCmd, "artstress eps", arg[iarg + 1]);
  art_n = DSPHArgs::integer(error, FLERR, kCmd, "artstress n", arg[iarg + 2]);
  if (art_eps <= 0.0 || art_eps > 1.0)
    error->all(FLERR, "Pair style dsph/solid: artstress eps must be in (0,1], got {}", art_eps);
  if (art_n < 1 || art_n > 12)
    error->all(FLERR, "Pair style dsph/solid: artstress exponent n must be 1..12, got {}", art_n);
  iarg += 3;
  // optional form; no other keyword has these names
  art_mode = ART_STANDARD;
  if (iarg < narg) {
    const std::string form = arg[iarg];
    if (form == "dissipative") art_mode = ART_DISSIPATIVE;
    else if (form == "shifted") art_mode = ART_SHIFTED;
    if (form == "standard" || form == "dissipative" || form == "shifted") ++iarg;
  }
  return iarg;
}

/* ----------------------------------------------------------------------
   pair_coeff * * materials-file name1 ... nameN (NULL for other styles)
------------------------------------------------------------------------- */

void PairDSPHSolid::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  if (narg != 3 + ntypes)
    error->all(FLERR,
               "Pair coeff for dsph/solid: expected 'pair_coeff * * file' plus one material "
               "name (or NULL) per atom type: {} types, got {} names", ntypes, narg - 3);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Pair coeff for dsph/solid: type arguments must be '* *', got '{} {}'",
               arg[0], arg[1]);

  std::vector<DSPH::Material> table;
  read_materials(arg[2], table);

  map_element2type(ntypes, arg + 3);
  model.materials.clear();
  for (int e = 0; e < nelements; ++e) {
    int found = -1;
    for (size_t k = 0; k < table.size(); ++k)
      if (table[k].name == elements[e]) found = (int) k;
    if (found < 0) {
      std::string have;
      for (auto &m : table) have += (have.empty() ? "" : ", ") + m.name;
      error->all(FLERR, "Pair coeff for dsph/solid: material '{}' is not in {} (it has: {})",
                 elements[e], arg[2], have);
    }
    model.materials.push_back(table[found]);
  }
  // pair_coeff * * lists the materials in type order: element e is material e
  model.material_of.assign(map, map + ntypes + 1);
  mat_cL.clear();
  for (auto &m : model.materials) mat_cL.push_back(m.longitudinal_speed());
}

void PairDSPHSolid::read_materials(const char *file, std::vector<DSPH::Material> &out)
{
  // rank 0 reads and checks, then everyone gets the table or the same error;
  // a material travels as kPacked numbers
  constexpr int kPacked = 10;
  std::string err, packed_names;
  std::vector<double> packed;
  if (comm->me == 0) {
    const std::string path = utils::get_potential_file_path(file);
    if (path.empty())
      err = fmt::format("cannot open materials file {}", file);
    else if (utils::get_potential_units(path, "dsph/solid materials").empty())
      err = fmt::format("materials file {} must declare 'UNITS: si' in its first line", file);
    else {
      // LAMMPS' reader checks the units and logs the DATE; the text is parsed
      // here, where the line numbers are known
      { PotentialFileReader check(lmp, file, "dsph/solid materials"); }
      std::ifstream in(path.c_str());
      try {
        out = DSPH::read_materials(in);
      } catch (DSPH::InputError &e) {
        if (e.line > 0)
          err = fmt::format("materials file {}, line {}: {}", file, e.line, e.detail);
        else
          err = fmt::format("materials file {} {}", file, e.detail);
      }
    }
    for (auto &m : out) {
      packed_names += m.name + " ";
      double v[kPacked] = {m.rho0, m.K, m.G, m.damage.k, m.damage.m, m.damage.cg, m.friction,
                           m.damage.crack_band() ? 1.0 : 0.0, m.damage.ft, m.damage.Gf};
      packed.insert(packed.end(), v, v + kPacked);
    }
  }
  int n = err.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (n) {
    err.resize(n);
    MPI_Bcast(&err[0], n, MPI_CHAR, 0, world);
    error->all(FLERR, "Pair coeff for dsph/solid: {}", err);
  }
  int nmat = out.size(), nchar = packed_names.size();
  MPI_Bcast(&nmat, 1, MPI_INT, 0, world);
  MPI_Bcast(&nchar, 1, MPI_INT, 0, world);
  packed.resize(kPacked * nmat);
  packed_names.resize(nchar);
  MPI_Bcast(packed.data(), kPacked * nmat, MPI_DOUBLE, 0, world);
  MPI_Bcast(&packed_names[0], nchar, MPI_CHAR, 0, world);
  if (comm->me != 0) {
    Tokenizer names(packed_names);
    for (int k = 0; k < nmat; ++k) {
      DSPH::Material m;
      m.name = names.next();
      const double *p = &packed[kPacked * k];
      m.rho0 = p[0];
      m.K = p[1];
      m.G = p[2];
      m.damage.k = p[3];
      m.damage.m = p[4];
      m.damage.cg = p[5];
      m.friction = p[6];
      m.damage.law = p[7] != 0.0 ? DSPH::DamageLaw::CrackBand : DSPH::DamageLaw::GradyKipp;
      m.damage.ft = p[8];
      m.damage.Gf = p[9];
      out.push_back(m);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairDSPHSolid::init_style()
{
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "Pair style dsph/solid requires 'units si', not units {}", update->unit_style);
  if (!atom->tag_enable) error->all(FLERR, "Pair style dsph/solid requires atom IDs");
  // the integrator advances the state (fix pre_force); found by style, so
  // the pair style needs none of its interface
  if (!DSPHCompat::find_fix_by_style(modify, "dsph/integrate"))
    error->all(FLERR, "Pair style dsph/solid requires fix dsph/integrate (it advances the "
                      "particle state)");
  store = FixDSPHState::of(modify);
  if (!store || !state.bind(atom))
    error->all(FLERR, "Pair style dsph/solid: the per-particle state (custom per-atom arrays "
                      "dsph_rho, dsph_stress, ...) is missing; fix {} was deleted", fix_id);
  // the reference position and neighbour count exist only where needed
  if (model.formulation_total && !state.has(X0)) {
    store->enable(REFERENCE);
    state.bind(atom);
  }
  // the state is a rate form (rho and S are integrated in time, not
  // functions of the positions): there is no energy to minimise
  if (update->whichflag == 2)
    error->all(FLERR, "Pair style dsph/solid cannot be used with minimize: density and stress "
                      "are integrated in time, not functions of the positions, so there is no "
                      "potential energy to minimise; relax a scene with a damped run instead "
                      "(fix viscous, see examples/koyna)");
  if (model.materials.empty())
    error->all(FLERR, "Pair style dsph/solid: pair_coeff has not been set");
  // force->init() comes before modify->init(): the fixes and computes
  // read this model in their init
  if (model.formulation_total)
    for (auto &m : model.materials)
      if (m.damageable())
        error->all(FLERR, "Pair style dsph/solid: formulation total is for intact elastic "
                          "material; material {} is damageable (k, m given in the materials "
                          "file): use formulation plain or corrected for damage", m.name);
  store->model = model;
  singular_warned = 0;    // the count of particles with the plain gradient, once per run
  DSPHCompat::request_neighbor_list(this, neighbor, instance_me, model.full_list);
  // sum r.F over owned and ghost atoms is only the virial with a half list
  no_virial_fdotr_compute = model.full_list ? 1 : 0;
}

double PairDSPHSolid::init_one(int i, int j)
{
  if (setflag[i][j] == 0) error->all(FLERR, "Pair style dsph/solid: all pair coeffs are not set");
  return cut_global;
}

void PairDSPHSolid::destroy_work()
{
  memory->destroy(pmass);
  memory->destroy(pvol);
  memory->destroy(art_active);
  memory->destroy(art_fref);
  memory->destroy(pmat);
  memory->destroy(pcL);
  DSPHCompat::destroy_rows(memory, sig_rho2);
  DSPHCompat::destroy_rows(memory, art);
  DSPHCompat::destroy_rows(memory, vmoment);
  DSPHCompat::destroy_rows(memory, fvisc);
  DSPHCompat::destroy_rows(memory, bcorr);
  DSPHCompat::destroy_rows(memory, amat);
  DSPHCompat::destroy_rows(memory, tl_m);
  DSPHCompat::destroy_rows(memory, tl_g);
  memory->destroy(tl_found);
}

void PairDSPHSolid::grow_work(int n)
{
  nmax = n;
  destroy_work();
  memory->create(pmat, nmax, "pair:pmat");
  memory->create(pcL, nmax, "pair:pcL");
  memory->create(pmass, nmax, "pair:pmass");
  memory->create(art_active, nmax, "pair:art_active");
  memory->create(art_fref, nmax, "pair:art_fref");
  DSPHCompat::create_rows(memory, fvisc, nmax, "pair:fvisc");
  if (model.formulation_corrected) {
    memory->create(pvol, nmax, "pair:pvol");
    DSPHCompat::create_rows(memory, vmoment, nmax, "pair:vmoment");
    DSPHCompat::create_rows(memory, bcorr, nmax, "pair:bcorr");
    DSPHCompat::create_rows(memory, amat, nmax, "pair:amat");
  }
  if (model.formulation_total) {
    DSPHCompat::create_rows(memory, amat, nmax, "pair:amat");
    DSPHCompat::create_rows(memory, tl_m, nmax, "pair:tl_m");
    DSPHCompat::create_rows(memory, tl_g, nmax, "pair:tl_g");
    memory->create(tl_found, nmax, "pair:tl_found");
  }
  DSPHCompat::create_rows(memory, sig_rho2, nmax, "pair:sig_rho2");
  DSPHCompat::create_rows(memory, art, nmax, "pair:art");
}

int PairDSPHSolid::list_kind() const
{
  return model.full_list ? DSPH::FULL_LIST
      : force->newton_pair ? DSPH::HALF_NEWTON_ON
                           : DSPH::HALF_NEWTON_OFF;
}

DSPH::NeighView PairDSPHSolid::neigh_view() const
{
  return DSPH::NeighView{list->inum, list->ilist, list->numneigh, list->firstneigh, NEIGHMASK};
}

/* ----------------------------------------------------------------------
   per particle (owned and ghost): damaged stress / rho^2 and artificial
   stress of the current (advanced) state. The artificial stress is built from
   the damaged stress: it counters the tension that actually acts, and a
   fully damaged particle, which carries none, gets none.
------------------------------------------------------------------------- */

void PairDSPHSolid::particle_stresses(int nall)
{
  int *type = atom->type;
  double *rhoe = state.scalar(RHO), *De = state.scalar(DAMAGE);
  double **Se = state.tensor(STRESS), **Sr = state.tensor(RUBBLE);
  double *rmass = atom->rmass, *mass = atom->mass;
  const int dim = domain->dimension;
  for (int i = 0; i < nall; ++i) {
    const int im = map[type[i]];
    pmat[i] = im;
    if (im < 0) continue;
    pmass[i] = rmass ? rmass[i] : mass[type[i]];
    pcL[i] = mat_cL[im];
    const DSPH::Material &mat = model.materials[im];
    double sig[6];
    DSPH::acting_stress(model.damaged_stress, mat.pressure(rhoe[i]), Se[i], Sr[i], De[i], sig);
    const double inv_rho2 = 1.0 / (rhoe[i] * rhoe[i]);
    for (int k = 0; k < 6; ++k) sig_rho2[i][k] = sig[k] * inv_rho2;
    // formulation corrected: sigma B^-T and the volume m/rho of the state
    if (model.formulation_corrected) {
      pvol[i] = pmass[i] / rhoe[i];
      DSPH::stress_times_correction(sig, bcorr[i], 1.0, amat[i]);
    }
    if (art_eps > 0.0) {
      DSPH::artificial_stress(sig, rhoe[i], art_eps, dim, art[i]);
      // a particle without tension has R = 0: its pairs skip the term
      bool any = false;
      for (int k = 0; k < 6; ++k) any = any || art[i][k] != 0.0;
      art_active[i] = any ? 1 : 0;
    }
  }
}

/* ----------------------------------------------------------------------
   forces of the current state; the state is not changed, so run 0, rerun
   and repeated evaluations are safe
------------------------------------------------------------------------- */

void PairDSPHSolid::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (atom->nmax > nmax || (model.formulation_corrected && !bcorr) ||
      (model.formulation_total && !tl_m))
    grow_work(std::max(atom->nmax, nmax));
  if (model.formulation_total) {
    tl_forces();
    pvector[0] = (double) nsingular;
    if (vflag_fdotr) virial_fdotr_compute();
    return;
  }

  // ghosts need v_eval for the viscosity; the rate pass of this step sent it
  // (rho follows with the state)
  if (!store->veval_sent) {
    comm_stage = COMM_VEL;
    DSPHCompat::forward_comm(comm, this);
  }
  store->veval_sent = false;
  forces_of_state();
  pvector[0] = (double) nsingular;
  // once per run, at its first force evaluation (setup): say how many
  // particles keep the plain gradient
  if (model.formulation_corrected && !singular_warned) {
    singular_warned = 1;
    bigint all = 0;
    MPI_Allreduce(&nsingular, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (all > 0 && comm->me == 0)
      error->warning(FLERR, "Pair style dsph/solid: formulation corrected: {} particles have too "
                            "few neighbours to invert the kernel moment B (|det B| <= {}) and "
                            "use the plain kernel gradient; compute pair dsph/solid gives their "
                            "number at each step", all,
                     DSPH::moment_det_min_formulation(domain->dimension));
  }
  if (eflag) tally_energy();
  if (vflag_fdotr) virial_fdotr_compute();
}

// elastic strain energy of the acting stress as the pair energy
void PairDSPHSolid::tally_energy()
{
  int *type = atom->type;
  double *rho = state.scalar(RHO), *rmass = atom->rmass, *mass = atom->mass;
  double *D = state.scalar(DAMAGE);
  double **S = state.tensor(STRESS), **Sr = state.tensor(RUBBLE);
  for (int i = 0; i < atom->nlocal; ++i) {
    const int im = map[type[i]];
    if (im < 0) continue;
    const DSPH::Material &mat = model.materials[im];
    const double vol = (rmass ? rmass[i] : mass[type[i]]) / rho[i];
    const double e = vol *
        DSPH::acting_energy_density(model.damaged_stress, mat.pressure(rho[i]), S[i], Sr[i], D[i],
                                    mat.K, mat.G);
    if (eflag_global) eng_vdwl += e;
    if (eflag_atom) eatom[i] += e;
  }
}

namespace {
// the dispatch targets of the pair's passes
struct MomentRun {
  PairDSPHSolid &pair;
  template <int SHAPE, int DIM_2, int LIST> void run() { pair.moment_pass<SHAPE, DIM_2, LIST>(); }
};
struct ForceRun {
  PairDSPHSolid &pair;
  template <int SHAPE, int DIM_2, int LIST, int VISC, int ART, int FORM> void run()
  {
    pair.force_pass<SHAPE, DIM_2, LIST, VISC, ART, FORM>();
  }
};
struct ShiftedRun {
  PairDSPHSolid &pair;
  template <int SHAPE> void run() { pair.shifted_reference<SHAPE>(); }
};
}    // namespace

void PairDSPHSolid::forces_of_state()
{
  comm_stage = COMM_STATE;
  DSPHCompat::forward_comm(comm, this);
  store->state_sent_step = update->ntimestep;
  store->state_sent_build = neighbor->lastcall;
  const int kernel = (int) model.kernel, dim_2 = domain->dimension - 2, listkind = list_kind();
  if (model.formulation_corrected) {
    // the correction B^-T of the force positions, then to the ghosts (the
    // rate pass has B of the half-step positions: reused here it conserves
    // the energy as well, but not the angular momentum)
    MomentRun moment{*this};
    DSPH::dispatch(moment, DSPH::Choice<2>(kernel), DSPH::Choice<2>(dim_2),
                   DSPH::Choice<3>(listkind));
    correction_of_moment();
    comm_stage = COMM_BCORR;
    DSPHCompat::forward_comm(comm, this);
  }
  particle_stresses(atom->nlocal + atom->nghost);
  if (art_eps > 0.0 && art_mode == ART_SHIFTED) {
    ShiftedRun shifted{*this};
    DSPH::dispatch(shifted, DSPH::Choice<2>(kernel));
  }

  const bool visc = (visc_alpha > 0.0 || visc_beta > 0.0);
  // fvisc holds the forces whose work is booked as dissipation
  const bool book = visc || (art_eps > 0.0 && art_mode == ART_DISSIPATIVE);
  if (book) {
    const int nall = atom->nlocal + atom->nghost;
    for (int i = 0; i < nall; ++i) fvisc[i][0] = fvisc[i][1] = fvisc[i][2] = fvisc[i][3] = 0.0;
  }
  // artificial stress 0: none, 1: standard, 2: dissipative or shifted (the
  // standard pair loop stays free of their per-pair tests)
  const int artflag = (art_eps > 0.0) ? ((art_mode == ART_STANDARD) ? 1 : 2) : 0;
  ForceRun forces{*this};
  DSPH::dispatch(forces, DSPH::Choice<2>(kernel), DSPH::Choice<2>(dim_2),
                 DSPH::Choice<3>(listkind), DSPH::Choice<2>(visc ? 1 : 0), DSPH::Choice<3>(artflag),
                 DSPH::Choice<2>(model.formulation_corrected ? 1 : 0));
  if (book && listkind == DSPH::HALF_NEWTON_ON) {
    reverse_stage = REVERSE_VISC;
    DSPHCompat::reverse_comm(comm, this);
  }
}

// artstress shifted: per particle (owned and ghost) f^n at the spacing its
// density implies
template <int SHAPE> void PairDSPHSolid::shifted_reference()
{
  const DSPH::Kernel<DSPH::ShapeOf<SHAPE>> kernel(domain->dimension, model.h);
  const double w_dx = kernel.w(model.dx);
  double *rho = state.scalar(RHO);
  for (int i = 0; i < atom->nlocal + atom->nghost; ++i) {
    if (pmat[i] < 0) continue;
    const double d = DSPH::artificial_stress_mean_spacing(
        model.dx, rho[i] / model.materials[pmat[i]].rho0, domain->dimension);
    art_fref[i] = DSPH::artificial_stress_factor(kernel.w(d), w_dx, art_n);
  }
}

double PairDSPHSolid::viscous_power(double **v) const
{
  if (visc_alpha <= 0.0 && visc_beta <= 0.0 && !(art_eps > 0.0 && art_mode == ART_DISSIPATIVE)) return 0.0;
  double p = 0.0;
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; ++i)
    if (map[type[i]] >= 0) p -= fvisc[i][0] * v[i][0] + fvisc[i][1] * v[i][1] + fvisc[i][2] * v[i][2];
  return p;
}

/* ----------------------------------------------------------------------
   formulation corrected: the kernel moment B at the force positions with
   the volumes of the state, and per owned particle C = B^-T (the identity
   where B cannot be inverted). With B, V and the positions of the force
   pass, sum_k F_k . v_k = -sum_i V_i sigma_i : L~_i holds for any velocity
   field with the same operator, so also the torque of a rigid rotation
   vanishes (angular momentum is conserved).
------------------------------------------------------------------------- */

namespace {
template <class Shape, int DIM> struct MomentPass {
  const DSPH::Kernel<Shape> kernel;
  DSPH::Rows<9> vmoment;
  const double *pvol;
  double ci;
  double *Bi;

  DSPH_ALWAYS_INLINE void begin(int i)
  {
    ci = -pvol[i];
    Bi = vmoment[i];
  }
  DSPH_ALWAYS_INLINE void pair(int, int j, double dxij, double dyij, double dzij, double, double r,
                               bool jown)
  {
    const double dwr = kernel.dwdr(r) / r;
    const double gx = dwr * dxij, gy = dwr * dyij, gz = dwr * dzij;    // grad_i W_ij
    // B_i += V_j (x_j - x_i) (x) grad_i W; the same form for j
    DSPH::add_outer<DIM>(Bi, -pvol[j], dxij, dyij, dzij, gx, gy, gz);
    if (jown) DSPH::add_outer<DIM>(vmoment[j], ci, dxij, dyij, dzij, gx, gy, gz);
  }
  DSPH_ALWAYS_INLINE void end(int) {}
};
}    // namespace

template <int SHAPE, int DIM_2, int LIST> void PairDSPHSolid::moment_pass()
{
  constexpr int DIM = DIM_2 + 2;
  const int nall = atom->nlocal + atom->nghost;
  double *rho = state.scalar(RHO);
  double *rmass = atom->rmass, *mass = atom->mass;
  int *type = atom->type;
  for (int i = 0; i < nall; ++i) {
    for (int k = 0; k < 9; ++k) vmoment[i][k] = 0.0;
    pmat[i] = map[type[i]];
    if (pmat[i] < 0) continue;
    pmass[i] = rmass ? rmass[i] : mass[type[i]];
    pvol[i] = pmass[i] / rho[i];
  }
  MomentPass<DSPH::ShapeOf<SHAPE>, DIM> pass{DSPH::Kernel<DSPH::ShapeOf<SHAPE>>(DIM, model.h),
                                             vmoment, pvol, 0.0, nullptr};
  DSPH::visit_pairs<DIM, LIST>(neigh_view(), pmat, atom->x, cut_global * cut_global, atom->nlocal,
                               pass);
  if (LIST == DSPH::HALF_NEWTON_ON) {
    reverse_stage = REVERSE_MOMENT;
    DSPHCompat::reverse_comm(comm, this);
  }
}

void PairDSPHSolid::correction_of_moment()
{
  nsingular = 0;
  const int dim = domain->dimension;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (pmat[i] < 0) {
      for (int k = 0; k < 9; ++k) bcorr[i][k] = (k % 4 == 0) ? 1.0 : 0.0;
      continue;
    }
    if (!DSPH::moment_correction(vmoment[i], dim, bcorr[i], DSPH::moment_det_min_formulation(dim)))
      ++nsingular;
  }
}

/* ----------------------------------------------------------------------
   the force pass: stress divergence, artificial viscosity and artificial
   stress
------------------------------------------------------------------------- */

template <class Shape, int DIM, int VISC, int ART, int FORM> struct PairDSPHSolid::ForcePass {
  // copies of what the loop reads, so that none of it is reloaded per pair
  PairDSPHSolid &p;
  const DSPH::Kernel<Shape> kernel;
  double **f, **ve;
  DSPH::Rows<4> fvisc;
  const double *rho, *pcL, *pmass, *pvol, *art_fref;
  DSPH::Rows<6> sig_rho2;
  DSPH::Rows<9> amat;
  DSPH::Rows<6> art;
  const int *art_active;
  const double h, visc_alpha, visc_beta, inv_w_dx;
  const int artn;
  const bool art_diss, art_shift, tally, full, newton;
  const int nlocal;
  // per particle i
  double cLi = 0.0, vxi = 0.0, vyi = 0.0, vzi = 0.0, mi = 0.0, rhoi = 0.0, pvi = 0.0;
  const double *si = nullptr, *ai = nullptr, *ri = nullptr;
  int arti = 0;
  double fxi = 0.0, fyi = 0.0, fzi = 0.0;

  ForcePass(PairDSPHSolid &pair, int list) :
      p(pair), kernel(DIM, pair.model.h), f(pair.atom->f), ve(pair.state.tensor(V_EVAL)),
      fvisc(pair.fvisc), rho(pair.state.scalar(RHO)), pcL(pair.pcL), pmass(pair.pmass),
      pvol(pair.pvol), art_fref(pair.art_fref), sig_rho2(pair.sig_rho2), amat(pair.amat),
      art(pair.art), art_active(pair.art_active), h(pair.model.h), visc_alpha(pair.visc_alpha),
      visc_beta(pair.visc_beta), inv_w_dx(1.0 / kernel.w(pair.model.dx)), artn(pair.art_n),
      art_diss(ART == 2 && pair.art_mode == ART_DISSIPATIVE),
      art_shift(ART == 2 && pair.art_mode == ART_SHIFTED), tally(pair.vflag_either != 0),
      full(list == DSPH::FULL_LIST), newton(list == DSPH::HALF_NEWTON_ON),
      nlocal(pair.atom->nlocal)
  {
  }

  DSPH_ALWAYS_INLINE void begin(int i)
  {
    cLi = pcL[i];
    vxi = ve[i][0];
    vyi = ve[i][1];
    vzi = (DIM == 3) ? ve[i][2] : 0.0;
    mi = pmass[i];
    rhoi = rho[i];
    si = sig_rho2[i];
    ai = FORM ? amat[i] : nullptr;
    pvi = FORM ? pvol[i] : 0.0;
    ri = art[i];
    arti = ART ? art_active[i] : 0;
    fxi = fyi = fzi = 0.0;
  }

  DSPH_ALWAYS_INLINE void end(int i)
  {
    f[i][0] += fxi;
    f[i][1] += fyi;
    if (DIM == 3) f[i][2] += fzi;
  }

  // T = sigma_i/rho_i^2 + sigma_j/rho_j^2 (- Pi) (+ f^n (R_i + R_j)),
  // Voigt order xx yy zz xy xz yz; in 2D only xx, yy, xy act.
  // formulation corrected: T holds only the viscous and artificial terms;
  // the stress acts through V_i V_j (sigma_i C_i + sigma_j C_j)
  struct Term {
    int i, j;
    double dx, dy, dz, rsq;
    bool jown;
    double w, dwr, gx, gy, gz, mj;    // kernel, grad_i W_ij, m_j
    double txx, tyy, txy, tzz, txz, tyz;
  };

  DSPH_ALWAYS_INLINE void pair(int i, int j, double dxij, double dyij, double dzij, double rsq,
                               double r, bool jown)
  {
    Term q{i, j, dxij, dyij, dzij, rsq, jown, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
           0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    double dwdr;
    const bool art_pair = ART && (arti || art_active[j]);
    if (art_pair)
      kernel.w_and_dwdr(r, q.w, dwdr);
    else
      dwdr = kernel.dwdr(r);
    q.dwr = dwdr / r;
    q.gx = q.dwr * dxij;
    q.gy = q.dwr * dyij;
    q.gz = q.dwr * dzij;
    q.mj = pmass[j];
    if (!FORM) {
      const double *sj = sig_rho2[j];
      q.txx = si[0] + sj[0];
      q.tyy = si[1] + sj[1];
      q.txy = si[3] + sj[3];
      if (DIM == 3) {
        q.tzz = si[2] + sj[2];
        q.txz = si[4] + sj[4];
        q.tyz = si[5] + sj[5];
      }
    }
    if (VISC) viscosity(q);
    if (art_pair) artificial_stress(q);
    apply(q);
  }

  // Monaghan's artificial viscosity, kept apart in fvisc so the integrator
  // can book the work it does; [3]: half the pair's dissipation rate
  // -F_ij.(v_i - v_j) >= 0 each
  DSPH_ALWAYS_INLINE void viscosity(Term &q)
  {
    const int j = q.j;
    const double dvx = vxi - ve[j][0], dvy = vyi - ve[j][1];
    const double dvz = (DIM == 3) ? vzi - ve[j][2] : 0.0;
    const double vdotr = dvx * q.dx + dvy * q.dy + ((DIM == 3) ? dvz * q.dz : 0.0);
    if (!(vdotr < 0.0)) return;
    const double pi = DSPH::monaghan_viscosity(vdotr, q.rsq, h, 0.5 * (cLi + pcL[j]),
                                               0.5 * (rhoi + rho[j]), visc_alpha, visc_beta);
    q.txx -= pi;
    q.tyy -= pi;
    if (DIM == 3) q.tzz -= pi;
    const double c = -mi * q.mj * pi;
    const double half_diss = -0.5 * c * q.dwr * vdotr;
    fvisc[q.i][0] += c * q.gx;
    fvisc[q.i][1] += c * q.gy;
    if (DIM == 3) fvisc[q.i][2] += c * q.gz;
    fvisc[q.i][3] += half_diss;
    if (q.jown) {
      fvisc[j][0] -= c * q.gx;
      fvisc[j][1] -= c * q.gy;
      if (DIM == 3) fvisc[j][2] -= c * q.gz;
      fvisc[j][3] += half_diss;
    }
  }

  DSPH_ALWAYS_INLINE void artificial_stress(Term &q)
  {
    const int i = q.i, j = q.j;
    double fn = DSPH::int_power(q.w * inv_w_dx, artn);
    // shifted form: less its value at the pair's mean spacing, so a
    // smoothly strained lattice feels almost none of it and only pairs
    // closer than their neighbourhood are pushed apart
    if (art_shift) fn = DSPH::artificial_stress_factor_shifted(fn, art_fref[i], art_fref[j]);
    const double *rj = art[j];
    if (!art_diss) {
      q.txx += (ri[0] + rj[0]) * fn;
      q.tyy += (ri[1] + rj[1]) * fn;
      q.txy += (ri[3] + rj[3]) * fn;
      if (DIM == 3) {
        q.tzz += (ri[2] + rj[2]) * fn;
        q.txz += (ri[4] + rj[4]) * fn;
        q.tyz += (ri[5] + rj[5]) * fn;
      }
      return;
    }
    // dissipative form: the pair force acts only while its power on the
    // relative (half-step) velocity is <= 0, so it can only resist
    // relative motion and never adds energy; its work is booked with the
    // viscous forces
    const double axx = (ri[0] + rj[0]) * fn, ayy = (ri[1] + rj[1]) * fn, axy = (ri[3] + rj[3]) * fn;
    const double azz = (DIM == 3) ? (ri[2] + rj[2]) * fn : 0.0;
    const double axz = (DIM == 3) ? (ri[4] + rj[4]) * fn : 0.0;
    const double ayz = (DIM == 3) ? (ri[5] + rj[5]) * fn : 0.0;
    const double c = mi * q.mj;
    const double fax = c * (axx * q.gx + axy * q.gy + axz * q.gz);
    const double fay = c * (axy * q.gx + ayy * q.gy + ayz * q.gz);
    const double faz = (DIM == 3) ? c * (axz * q.gx + ayz * q.gy + azz * q.gz) : 0.0;
    const double dvx = vxi - ve[j][0], dvy = vyi - ve[j][1];
    const double dvz = (DIM == 3) ? vzi - ve[j][2] : 0.0;
    if (!(fax * dvx + fay * dvy + ((DIM == 3) ? faz * dvz : 0.0) <= 0.0)) return;
    q.txx += axx;
    q.tyy += ayy;
    q.txy += axy;
    if (DIM == 3) {
      q.tzz += azz;
      q.txz += axz;
      q.tyz += ayz;
    }
    fvisc[i][0] += fax;
    fvisc[i][1] += fay;
    if (DIM == 3) fvisc[i][2] += faz;
    if (q.jown) {
      fvisc[j][0] -= fax;
      fvisc[j][1] -= fay;
      if (DIM == 3) fvisc[j][2] -= faz;
    }
  }

  // F_i = m_i m_j (T . grad_i W) (+ V_i V_j (A_i + A_j) . grad_i W with
  // A = sigma B^-T, formulation corrected), and its reaction on j
  DSPH_ALWAYS_INLINE void apply(const Term &q)
  {
    const int i = q.i, j = q.j;
    const double gx = q.gx, gy = q.gy, gz = q.gz;
    const double mm = mi * q.mj;
    double fx = 0.0, fy = 0.0, fz = 0.0;
    if (!FORM || VISC || ART) {
      if (DIM == 3) {
        fx = mm * (q.txx * gx + q.txy * gy + q.txz * gz);
        fy = mm * (q.txy * gx + q.tyy * gy + q.tyz * gz);
        fz = mm * (q.txz * gx + q.tyz * gy + q.tzz * gz);
      } else {
        fx = mm * (q.txx * gx + q.txy * gy);
        fy = mm * (q.txy * gx + q.tyy * gy);
      }
    }
    if (FORM) {
      const double *aj = amat[j];
      const double vv = pvi * pvol[j];
      if (DIM == 3) {
        fx += vv * ((ai[0] + aj[0]) * gx + (ai[1] + aj[1]) * gy + (ai[2] + aj[2]) * gz);
        fy += vv * ((ai[3] + aj[3]) * gx + (ai[4] + aj[4]) * gy + (ai[5] + aj[5]) * gz);
        fz += vv * ((ai[6] + aj[6]) * gx + (ai[7] + aj[7]) * gy + (ai[8] + aj[8]) * gz);
      } else {
        fx += vv * ((ai[0] + aj[0]) * gx + (ai[1] + aj[1]) * gy);
        fy += vv * ((ai[3] + aj[3]) * gx + (ai[4] + aj[4]) * gy);
      }
    }
    fxi += fx;
    fyi += fy;
    if (DIM == 3) fzi += fz;
    if (q.jown) {
      f[j][0] -= fx;
      f[j][1] -= fy;
      if (DIM == 3) f[j][2] -= fz;
    }
    if (tally) {
      if (full)
        p.ev_tally_xyz_full(i, 0.0, 0.0, fx, fy, fz, q.dx, q.dy, q.dz);
      else
        p.ev_tally_xyz(i, j, nlocal, newton, 0.0, 0.0, fx, fy, fz, q.dx, q.dy, q.dz);
    }
  }
};

template <int SHAPE, int DIM_2, int LIST, int VISC, int ART, int FORM>
void PairDSPHSolid::force_pass()
{
  constexpr int DIM = DIM_2 + 2;
  using Shape = DSPH::ShapeOf<SHAPE>;
  ForcePass<Shape, DIM, VISC, ART, FORM> pass(*this, LIST);
  DSPH::visit_pairs<DIM, LIST>(neigh_view(), pmat, atom->x, cut_global * cut_global, atom->nlocal,
                               pass);
}

/* ---------------------------------------------------------------------- */

int PairDSPHSolid::pack_forward_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  double *rho = state.scalar(RHO), *D = state.scalar(DAMAGE);
  double **S = state.tensor(STRESS), **ve = state.tensor(V_EVAL), **Sr = state.tensor(RUBBLE);
  const bool rubble = model.damaged_stress == DSPH::DamagedStress::Degrade;
  const GhostVelocity velocity(domain, atom->mask, pbc_flag, pbc);
  const bool d3 = domain->dimension == 3;
  if (comm_stage >= TL_COMM_REF) return tl_pack_forward(n, list, buf, pbc_flag, pbc);
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    if (comm_stage == COMM_VEL) {
      m += velocity.pack(ve[j], j, buf + m);
    } else if (comm_stage == COMM_BCORR) {
      if (!d3) {
        buf[m++] = bcorr[j][0];
        buf[m++] = bcorr[j][1];
        buf[m++] = bcorr[j][3];
        buf[m++] = bcorr[j][4];
      } else
        for (int c = 0; c < 9; ++c) buf[m++] = bcorr[j][c];
    } else {
      buf[m++] = rho[j];
      const int nc = d3 ? 6 : 4;    // 2d: xx yy zz xy
      for (int c = 0; c < nc; ++c) buf[m++] = S[j][c];
      buf[m++] = D[j];
      if (rubble)
        for (int c = 0; c < nc; ++c) buf[m++] = Sr[j][c];
    }
  }
  return m;
}

void PairDSPHSolid::unpack_forward_comm(int n, int first, double *buf)
{
  double *rho = state.scalar(RHO), *D = state.scalar(DAMAGE);
  double **S = state.tensor(STRESS), **ve = state.tensor(V_EVAL), **Sr = state.tensor(RUBBLE);
  const bool rubble = model.damaged_stress == DSPH::DamagedStress::Degrade;
  const bool d3 = domain->dimension == 3;
  if (comm_stage >= TL_COMM_REF) return tl_unpack_forward(n, first, buf);
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    if (comm_stage == COMM_VEL) {
      ve[i][0] = buf[m++];
      ve[i][1] = buf[m++];
      ve[i][2] = d3 ? buf[m++] : 0.0;
    } else if (comm_stage == COMM_BCORR) {
      if (!d3) {
        bcorr[i][0] = buf[m++];
        bcorr[i][1] = buf[m++];
        bcorr[i][3] = buf[m++];
        bcorr[i][4] = buf[m++];
        bcorr[i][2] = bcorr[i][5] = bcorr[i][6] = bcorr[i][7] = 0.0;
        bcorr[i][8] = 1.0;
      } else
        for (int c = 0; c < 9; ++c) bcorr[i][c] = buf[m++];
    } else {
      rho[i] = buf[m++];
      const int nc = d3 ? 6 : 4;
      for (int c = 0; c < nc; ++c) S[i][c] = buf[m++];
      if (!d3) S[i][4] = S[i][5] = 0.0;
      D[i] = buf[m++];
      if (rubble) {
        for (int c = 0; c < nc; ++c) Sr[i][c] = buf[m++];
        if (!d3) Sr[i][4] = Sr[i][5] = 0.0;
      }
    }
  }
}

// in 2D only the in-plane (xx xy yx yy) block of the 3x3 sums is nonzero
static const int kInPlane[4] = {0, 1, 3, 4};

int PairDSPHSolid::pack_reverse_comm(int n, int first, double *buf)
{
  const bool d3 = domain->dimension == 3;
  if (reverse_stage == TL_REVERSE) return tl_pack_reverse(n, first, buf);
  const int nc = d3 ? 9 : 4;
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    if (reverse_stage == REVERSE_MOMENT) {
      for (int k = 0; k < nc; ++k) buf[m++] = vmoment[i][d3 ? k : kInPlane[k]];
    } else {
      buf[m++] = fvisc[i][0];
      buf[m++] = fvisc[i][1];
      if (d3) buf[m++] = fvisc[i][2];
      buf[m++] = fvisc[i][3];
    }
  }
  return m;
}

void PairDSPHSolid::unpack_reverse_comm(int n, int *list, double *buf)
{
  const bool d3 = domain->dimension == 3;
  if (reverse_stage == TL_REVERSE) return tl_unpack_reverse(n, list, buf);
  const int nc = d3 ? 9 : 4;
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    if (reverse_stage == REVERSE_MOMENT) {
      for (int c = 0; c < nc; ++c) vmoment[j][d3 ? c : kInPlane[c]] += buf[m++];
    } else {
      fvisc[j][0] += buf[m++];
      fvisc[j][1] += buf[m++];
      if (d3) fvisc[j][2] += buf[m++];
      fvisc[j][3] += buf[m++];
    }
  }
}

double PairDSPHSolid::memory_usage()
{
  // sig_rho2, art (6 each), fvisc (4), pmass, pcL, art_fref; art_active,
  // pmat; formulation corrected: vmoment, bcorr, amat (9 each), pvol;
  // formulation total: amat, tl_m, tl_g (9 each), tl_found
  return (double) nmax * ((19 + (bcorr ? 28 : 0) + (tl_m ? 28 : 0)) * sizeof(double) +
                          2 * sizeof(int));
}
