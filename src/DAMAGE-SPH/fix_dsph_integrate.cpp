// DAMAGE-SPH: fix dsph/integrate -- per-particle state and time integration.
//
// Scheme (second order; a leapfrog in which density and stress are
// "position-like" and advanced with the half-step velocity):
//   initial : v_half = v + dt/2 a ; x += dt v_half ; v_eval = v_half
//   pre_force: rate pass (compute DSPH/RATES) at (x - dt/2 v_eval, v_eval):
//             drho/dt and velocity gradient; here -> dS/dt
//             advance_state(): rho, S += dt * rate
//             advance_damage(): D^(1/3) += dt/2 (r(old state) + r(new state))
//   pair    : forces from the new stress (viscosity with v_eval)
//   final   : v = v_half + dt/2 a
// For linear elasticity this is the staggered (Yee-type) scheme: no secular
// energy drift. v_eval is kept per particle, so the first force of a second
// run or after read_restart equals the one of an uninterrupted run.
// The state itself (per-particle arrays, running sums) is held by fix
// DSPH/STATE, which outlives this fix: unfix + fix continues it.
// v_eval has one writer per particle: this fix, except for the groups of
// fix dsph/ground, which prescribes x, v and v_eval of its particles (this
// fix leaves them alone, whatever the order of the two fixes).

#include "fix_dsph_integrate.h"

#include "compute_dsph_rates.h"
#include "fix_dsph_state.h"
// only for the viscous part of its forces, whose work is booked here
#include "pair_dsph_solid.h"

#include "atom.h"
#include "comm.h"
#include "dsph_args.h"
#include "dsph_compat.h"
#include "dsph_crack_band.h"
#include "dsph_damage.h"
#include "dsph_damaged_stress.h"
#include "dsph_elastic.h"
#include "dsph_fracture_energy.h"
#include "dsph_state.h"
#include "error.h"
#include "domain.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

using namespace DSPHState;

// ID of the rate pass this fix creates and drives
static const char *const kRatesId = "DSPH_RATES";

/* ---------------------------------------------------------------------- */

FixDSPHIntegrate::FixDSPHIntegrate(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), max_damage_step(1.0), cfl(0.3), rho_lo(0.5),
    rho_hi(2.0), dt_max_ratio(3.0), auto_dt(0), warned_dt(0), dt_stable(0.0), power_prev(0.0),
    box_setup(0.0), nlimited_run_start(0), pair(nullptr), store(nullptr), rates(nullptr),
    model(nullptr)
{
  if (narg < 3) error->all(FLERR, "Illegal fix dsph/integrate command: fix ID group dsph/integrate [keyword value ...]");

  for (int iarg = 3; iarg < narg;) iarg = parse_keyword(narg, arg, iarg);

  if (Fix *other = DSPHCompat::find_fix_by_style(modify, "dsph/integrate"))
    error->all(FLERR, "Fix dsph/integrate: only one instance is allowed (found fix {})",
               other->id);

  time_integrate = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 7;
  global_freq = 1;
  extscalar = 0;
  // dt and time are intensive; counts and energies are sums
  extvector = -1;
  extlist = new int[7]{0, 1, 0, 1, 1, 1, 1};
}

// one keyword at arg[iarg] and its values; returns the index of the next
int FixDSPHIntegrate::parse_keyword(int narg, char **arg, int iarg)
{
  using namespace DSPHArgs;
  const char *cmd = "Fix dsph/integrate";
  const std::string kw = arg[iarg];
  if (kw == "cfl") {
    cfl = keyword_number(error, FLERR, cmd, narg, arg, iarg, "a value");
    if (cfl <= 0.0 || cfl > 1.0)
      error->all(FLERR, "Fix dsph/integrate: cfl must be in (0,1], got {}", cfl);
  } else if (kw == "auto_dt") {
    auto_dt = keyword_yes_no(error, FLERR, cmd, narg, arg, iarg) ? 1 : 0;
  } else if (kw == "density_band") {
    need(error, FLERR, cmd, narg, arg, iarg, 2, "two values (lo hi)");
    rho_lo = number(error, FLERR, cmd, "density_band lo", arg[iarg + 1]);
    rho_hi = number(error, FLERR, cmd, "density_band hi", arg[iarg + 2]);
    if (rho_lo <= 0.0 || rho_lo >= 1.0 || rho_hi <= 1.0)
      error->all(FLERR,
                 "Fix dsph/integrate: density_band needs 0 < lo < 1 < hi (ratios rho/rho0), "
                 "got {} {}", rho_lo, rho_hi);
    return iarg + 3;
  } else if (kw == "max_damage_step") {
    max_damage_step = keyword_number(error, FLERR, cmd, narg, arg, iarg, "a value");
    if (max_damage_step <= 0.0 || max_damage_step > 1.0)
      error->all(FLERR, "Fix dsph/integrate: max_damage_step must be in (0,1], got {}",
                 max_damage_step);
  } else if (kw == "crack_speed_limit") {
    crack_limit = keyword_yes_no(error, FLERR, cmd, narg, arg, iarg);
  } else if (kw == "dt_max_ratio") {
    dt_max_ratio = keyword_number(error, FLERR, cmd, narg, arg, iarg, "a value (0 = no limit)");
    if (dt_max_ratio != 0.0 && !(dt_max_ratio >= 1.0))
      error->all(FLERR, "Fix dsph/integrate: dt_max_ratio must be >= 1, or 0 for no limit; got {}",
                 arg[iarg + 1]);
  } else
    error->all(FLERR,
               "Fix dsph/integrate: unknown keyword '{}' (allowed: cfl, auto_dt, "
               "density_band, max_damage_step, crack_speed_limit, dt_max_ratio)", kw);
  return iarg + 2;
}

// the state fix and the rate pass are made here, not in the constructor:
// Modify has stored this fix by now, so adding another one cannot take its
// slot
void FixDSPHIntegrate::post_constructor()
{
  if (!DSPHCompat::find_fix_by_id(modify, fix_id))
    modify->add_fix(std::string(fix_id) + " all DSPH/STATE");
  state_fix();
  if (!DSPHCompat::find_compute_by_id(modify, kRatesId))
    modify->add_compute(std::string(kRatesId) + " all DSPH/RATES");
}

// the state fix by ID, checked: the user may have deleted or replaced it
FixDSPHState *FixDSPHIntegrate::state_fix()
{
  Fix *f = DSPHCompat::find_fix_by_id(modify, fix_id);
  if (!f)
    error->all(FLERR, "Fix dsph/integrate: the particle state (fix {}) was deleted; define fix "
               "dsph/integrate again to start from a fresh state", fix_id);
  auto *s = dynamic_cast<FixDSPHState *>(f);
  if (!s)
    error->all(FLERR, "Fix dsph/integrate: fix ID {} is reserved for the particle state, but it "
               "is a fix of style {}", fix_id, f->style);
  return s;
}

/* ---------------------------------------------------------------------- */

FixDSPHIntegrate::~FixDSPHIntegrate()
{
  delete[] extlist;
  // the rate pass goes with its driver (the state stays)
  if (modify && DSPHCompat::find_compute_by_id(modify, kRatesId)) modify->delete_compute(kRatesId);
}

int FixDSPHIntegrate::setmask()
{
  return INITIAL_INTEGRATE | PRE_FORCE | FINAL_INTEGRATE | END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixDSPHIntegrate::init()
{
  pair = dynamic_cast<PairDSPHSolid *>(force->pair_match("dsph/solid", 0));
  if (!pair)
    error->all(FLERR, "Fix dsph/integrate requires pair_style dsph/solid (alone or in hybrid)");
  store = state_fix();
  state.bind(atom);
  model = &store->model;
  rates = dynamic_cast<ComputeDSPHRates *>(DSPHCompat::find_compute_by_id(modify, kRatesId));
  if (!rates)
    error->all(FLERR, "Fix dsph/integrate: compute {} (its rate pass) was deleted; define fix "
               "dsph/integrate again", kRatesId);
  // the groups whose motion fix dsph/ground prescribes
  prescribed_bits = 0;
  for (Fix *fix : DSPHCompat::fix_list(modify))
    if (strcmp(fix->style, "dsph/ground") == 0) prescribed_bits |= fix->groupbit;
  if (force->ftm2v != 1.0)
    error->all(FLERR, "Fix dsph/integrate requires 'units si' (materials are in SI units)");
  // timestep 0 would stop later as a blow-up, a negative one run backwards
  if (!(update->dt > 0.0) || !std::isfinite(update->dt))
    error->all(FLERR, "Fix dsph/integrate: the timestep must be > 0, got {} (timestep command)",
               update->dt);
}

/* ----------------------------------------------------------------------
   fresh particles get the reference state of their material
------------------------------------------------------------------------- */

void FixDSPHIntegrate::prepare_state()
{
  double *rho = scalar(RHO), *vol0 = scalar(VOL0);
  double **ve = tensor(V_EVAL), **v = atom->v;
  int *type = atom->type, *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int itype = type[i];
    if (!(mask[i] & groupbit)) {
      // the pair style would use a state nobody initialises or advances
      if (model->handles_type(itype))
        error->one(FLERR,
                   "Fix dsph/integrate: atom {} (type {}, a dsph/solid material) is not in the "
                   "fix group {}; every dsph/solid particle must be integrated by it",
                   atom->tag[i], itype, group->names[igroup]);
      continue;
    }
    if (!model->handles_type(itype))
      error->one(FLERR,
                 "Fix dsph/integrate: atom {} has type {}, which pair_coeff mapped to NULL; "
                 "dsph/integrate needs a dsph/solid material for every atom of its group",
                 atom->tag[i], itype);
    // a 2d box thicker than one lattice spacing makes create_atoms fill
    // several z layers, which the 2d kernel would count as neighbours
    if (domain->dimension == 2 && std::fabs(atom->x[i][2]) > 0.01 * model->dx)
      error->one(FLERR,
                 "Fix dsph/integrate: 2d run but atom {} has z = {:.6g}; dsph/solid needs all "
                 "particles in the plane z = 0 (make the box one lattice spacing thick in z, "
                 "e.g. region ... -0.5 0.5)", atom->tag[i], atom->x[i][2]);
    const double rho0 = model->material_of_type(itype).rho0;
    const double m = atom->rmass_flag ? atom->rmass[i] : atom->mass[itype];
    // fresh particles (created after the fix, or never set) get the
    // reference state of their material
    if (rho[i] <= 0.0) {
      rho[i] = rho0;
      for (int k = 0; k < 3; ++k) ve[i][k] = v[i][k];
      // the reference position (formulation total), unwrapped
      if (state.has(X0)) domain->unmap(atom->x[i], atom->image[i], tensor(X0)[i]);
    }
    if (vol0[i] <= 0.0) vol0[i] = m / rho0;
  }
  check_crack_band();
}

/* ----------------------------------------------------------------------
   the crack band's energy G_f / h_b per volume must exceed the elastic
   energy at its peak (snap-back otherwise): h_b = kCrackBandWidth spacings
   below 2 M G_f / f_t^2.  Wider bands get the strength that meets it
   (crack_band_strength_cap), said once per material for its widest
   particle; flaws need the strength's Weibull modulus.
------------------------------------------------------------------------- */

void FixDSPHIntegrate::check_crack_band()
{
  const int nmat = model->materials.size();
  std::vector<double> widest(nmat, 0.0), all(nmat, 0.0);
  bool any = false;
  for (int k = 0; k < nmat; ++k) any = any || model->materials[k].damage.crack_band();
  if (!any) return;
  const double *vol0 = scalar(VOL0);
  const int dim = domain->dimension;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit) || !model->handles_type(atom->type[i])) continue;
    const int k = model->material_of[atom->type[i]];
    widest[k] = std::max(widest[k], DSPH::particle_spacing(vol0[i], dim));
  }
  MPI_Allreduce(widest.data(), all.data(), nmat, MPI_DOUBLE, MPI_MAX, world);
  for (int k = 0; k < nmat; ++k) {
    const DSPH::Material &mat = model->materials[k];
    if (!mat.damage.crack_band() || !(all[k] > 0.0)) continue;
    if (model->flaws_seed && !(mat.damage.m > 0.0))
      error->all(FLERR,
                 "Fix dsph/integrate: pair_style dsph/solid flaws {} needs the Weibull modulus m of "
                 "the crack-band material {}'s strength: 'crackband f_t G_f mu m' in the "
                 "materials file", model->flaws_seed, mat.name);
    const double hmax = DSPH::crack_band_max_width(mat.damage.ft, mat.damage.Gf, mat.K, mat.G);
    const double hb = DSPH::kCrackBandWidth * all[k];
    if (hb >= hmax && comm->me == 0 && warned_band.insert(mat.name).second)
      error->warning(FLERR,
                     "Fix dsph/integrate: material {} (crackband f_t {:.6g} G_f {:.6g}): particle "
                     "spacing {:.6g} m gives a crack band h_b = {} x spacing = {:.6g} m, not below "
                     "the snap-back limit 2 M G_f / f_t^2 = {:.6g} m (M = K + 4G/3): its tensile "
                     "strength is lowered to sqrt(2 M G_f / h_b) = {:.6g} Pa, at which it breaks "
                     "without softening (the energy per crack area stays G_f). Particles up to "
                     "{:.6g} m keep f_t", mat.name, mat.damage.ft, mat.damage.Gf, all[k],
                     DSPH::kCrackBandWidth, hb, hmax,
                     DSPH::crack_band_strength_cap(mat.damage.Gf, mat.K, mat.G, hb),
                     hmax / DSPH::kCrackBandWidth);
  }
}

/* ----------------------------------------------------------------------
   threshold strain f / M of a crack-band particle: f_t, scattered with
   pair_style flaws (Weibull, modulus m, mean f_t), capped where its band
   cannot soften from it
------------------------------------------------------------------------- */

double FixDSPHIntegrate::crack_band_threshold(const DSPH::Material &mat, double vol0,
                                              std::uint64_t id) const
{
  const std::uint64_t seed = model->flaws_seed;
  const double scatter = (seed && mat.damage.m > 0.0)
      ? DSPH::weibull_unit_mean_scatter(DSPH::flaw_exponential(seed, id, 0), mat.damage.m)
      : 1.0;
  const double hb = DSPH::crack_band_width(vol0, domain->dimension);
  return DSPH::crack_band_particle_strength(mat.damage.ft, mat.damage.Gf, mat.K, mat.G, hb,
                                            scatter) /
      DSPH::crack_band_modulus(mat.K, mat.G);
}

void FixDSPHIntegrate::setup_pre_force(int)
{
  prepare_state();
  // a continuation keeps the half-step velocity of the last step, except
  // where the velocity was changed between runs (velocity, set, ...)
  double **ve = tensor(V_EVAL), **vend = tensor(V_END), **v = atom->v;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i)
    if (!(mask[i] & prescribed_bits) &&
        (!store->eval_valid || v[i][0] != vend[i][0] || v[i][1] != vend[i][1] ||
         v[i][2] != vend[i][2]))
      for (int k = 0; k < 3; ++k) ve[i][k] = v[i][k];
  // the rate of the current state starts the trapezoidal damage rule
  damage_rates(dmg_rate);
  double *dD = scalar(DDAMAGE);
  for (int i = 0; i < atom->nlocal; ++i) dD[i] = dmg_rate[i];
}

/* ----------------------------------------------------------------------
   the rates of the half-step state, then the state of the new step, which
   the pair style turns into forces
------------------------------------------------------------------------- */

void FixDSPHIntegrate::pre_force(int)
{
  // formulation total: the pair style computes the stress from the
  // positions (there is no rate form to advance)
  if (model->formulation_total) return;
  rates->rate_pass();
  stress_rates();
  advance_state();
  damage_rates(dmg_rate);
  advance_damage(dmg_rate.data());
}

/* ----------------------------------------------------------------------
   deviatoric stress rate (Jaumann, Hooke) of each particle from the
   velocity gradient of the rate pass, by the midpoint rule: the rotation
   terms of a forward-Euler step would grow |S|. The deviator of the damaged
   phase follows the same law (it exists once the particle is damaged).
------------------------------------------------------------------------- */

void FixDSPHIntegrate::stress_rates()
{
  int *type = atom->type;
  double **S = tensor(STRESS), **dS = tensor(DSTRESS);
  double **Sr = tensor(RUBBLE), **dSr = tensor(DRUBBLE);
  double *D = scalar(DAMAGE);
  const DSPH::Rows<9> &L = rates->velocity_gradient();
  const double hdt = 0.5 * update->dt;
  const bool plane = domain->dimension == 2;
  const bool rubble = model->damaged_stress == DSPH::DamagedStress::Degrade;
  const int *material_of = model->material_of.data();    // per type, -1 for none
  for (int i = 0; i < atom->nlocal; ++i) {
    const int im = material_of[type[i]];
    if (im < 0) continue;
    const double G = model->materials[im].G;
    const double(*Li)[3] = reinterpret_cast<const double(*)[3]>(L[i]);
    DSPH::deviatoric_stress_rate_midpoint(Li, S[i], G, hdt, plane, dS[i]);
    if (rubble && D[i] > 0.0) DSPH::deviatoric_stress_rate_midpoint(Li, Sr[i], G, hdt, plane, dSr[i]);
  }
}

/* ----------------------------------------------------------------------
   Grady-Kipp: d(D^1/3)/dt per owned particle from the undamaged stress of
   the current state, bounded by the crack speed. It does not depend on D,
   so the rate at the end of one step is the rate at the start of the next:
   the trapezoidal rule costs one principal stress per damageable particle
   and step. Crack-band materials get their eps_eff here and no rate.
------------------------------------------------------------------------- */

void FixDSPHIntegrate::damage_rates(std::vector<double> &rate)
{
  int *type = atom->type, *mask = atom->mask;
  tagint *tag = atom->tag;
  double *rho = scalar(RHO), *D = scalar(DAMAGE);
  double *eps_eff = scalar(EPS_EFF), *eps_min = scalar(EPS_MIN), *vol0 = scalar(VOL0);
  double **S = tensor(STRESS);
  const std::uint64_t seed = model->flaws_seed;
  const int dim = domain->dimension;
  rate.assign(atom->nlocal, 0.0);
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit) || !model->handles_type(type[i])) continue;
    const DSPH::Material &mat = model->material_of_type(type[i]);
    if (!mat.damageable()) continue;
    const bool band = mat.damage.crack_band();
    if (eps_min[i] <= 0.0)
      eps_min[i] = band ? crack_band_threshold(mat, vol0[i], (std::uint64_t) tag[i])
          : seed ? DSPH::weibull_flaw_threshold(vol0[i], mat.damage.k, mat.damage.m, seed,
                                                (std::uint64_t) tag[i])
                 : DSPH::damage_threshold_strain(vol0[i], mat.damage.k, mat.damage.m);
    if (D[i] >= 1.0) continue;
    double sig[6];
    DSPH::total_stress(mat.pressure(rho[i]), S[i], sig);
    eps_eff[i] = DSPH::effective_tensile_strain(DSPH::max_principal(sig), mat.K, mat.G);
    // the crack band is a law of the strain, not a rate: advance_damage
    // sets its D from eps_eff
    if (band) continue;
    const double alpha = DSPH::grady_kipp_alpha(mat.damage.cg, mat.damage.k, mat.damage.m);
    const double r = DSPH::damage_cuberoot_rate(eps_eff[i], eps_min[i], alpha, mat.damage.m);
    rate[i] = (r > 0.0 && crack_limit)
        ? DSPH::crack_speed_limited_rate(r, mat.damage.cg, DSPH::particle_radius(vol0[i], dim))
        : r;
  }
}

bigint FixDSPHIntegrate::count_limited()
{
  bigint all = 0;
  MPI_Allreduce(&state_fix()->nlimited_damage, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

void FixDSPHIntegrate::setup(int)
{
  nlimited_run_start = count_limited();
  power_prev = pair->viscous_power(atom->v);
  dt_stable = stable_timestep();
  box_setup = box_extent();
  // longitudinal sound speed per atom type (0 for types of other pair styles)
  cL_type.assign(atom->ntypes + 1, 0.0);
  vlim2_type.assign(atom->ntypes + 1, 0.0);
  // density band per type in kg/m^3 for check_sanity's fast path, slightly
  // inside the band (NaN fails both comparisons)
  rho_lo_type.assign(atom->ntypes + 1, 0.0);
  rho_hi_type.assign(atom->ntypes + 1, 0.0);
  for (int t = 1; t <= atom->ntypes; ++t)
    if (model->handles_type(t)) {
      const DSPH::Material &mat = model->material_of_type(t);
      cL_type[t] = mat.longitudinal_speed();
      rho_lo_type[t] = rho_lo * mat.rho0 * (1.0 + 1e-12);
      rho_hi_type[t] = rho_hi * mat.rho0 * (1.0 - 1e-12);
    }
  if (auto_dt) {
    reset_dt_global(dt_stable);
  } else if (dt_max_ratio > 0.0 && update->dt > dt_max_ratio * dt_stable) {
    error->all(FLERR,
               "Fix dsph/integrate: timestep {:.6g} is {:.3g} times the stable limit {:.6g} "
               "(cfl {} * h / (c_L + |v|)); such a run blows up at once. Use a smaller timestep, "
               "'auto_dt yes', or 'dt_max_ratio 0' to run it anyway",
               update->dt, update->dt / dt_stable, dt_stable, cfl);
  } else if (update->dt > dt_stable && !warned_dt) {
    warned_dt = 1;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix dsph/integrate: timestep {:.6g} exceeds the stable limit {:.6g} "
                     "(cfl {} * h / (c_L + |v|)); use a smaller timestep or 'auto_dt yes'",
                     update->dt, dt_stable, cfl);
  }
}

/* ---------------------------------------------------------------------- */

// as fix dt/reset: keep the elapsed time right and tell everyone
void FixDSPHIntegrate::reset_dt_global(double dt)
{
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (Fix *fix : DSPHCompat::fix_list(modify)) fix->reset_dt();
  DSPHCompat::output_reset_dt(output);
}

void FixDSPHIntegrate::initial_integrate(int)
{
  const double dt = update->dt, dth = 0.5 * dt;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double *rmass = atom->rmass, *mass = atom->mass;
  int *type = atom->type, *mask = atom->mask;
  double **ve = tensor(V_EVAL);

  // the viscous force of the last evaluation acts over this half kick too
  store->ediss_local += dth * power_prev;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit) || (mask[i] & prescribed_bits)) continue;
    const double dtfm = dth / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; ++k) {
      v[i][k] += dtfm * f[i][k];
      x[i][k] += dt * v[i][k];
      ve[i][k] = v[i][k];
    }
  }
  check_runaway();
}

/* ----------------------------------------------------------------------
   before the neighbour build: a particle that moves more than the skin in
   one step, or faster than sound, is a numerical runaway; caught here, it
   cannot first blow the shrink-wrapped box up and stall the binning
------------------------------------------------------------------------- */

void FixDSPHIntegrate::check_runaway()
{
  double **x = atom->x, **v = atom->v;
  int *type = atom->type, *mask = atom->mask;
  const double dt = update->dt, skin = neighbor->skin;
  // one bound per type, min(c_L, skin/dt), compared squared: no sqrt per particle
  const double step_v = skin / dt;
  for (std::size_t t = 1; t < cL_type.size(); ++t) {
    const double lim = std::min(cL_type[t], step_v);
    vlim2_type[t] = lim * lim;
  }
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    if (v2 <= vlim2_type[type[i]]) continue;
    const double vmag = std::sqrt(v2);
    error->one(FLERR,
               "Fix dsph/integrate: runaway particle at step {}: particle {} at "
               "({:.6g} {:.6g} {:.6g}) has |v| = {:.6g} m/s (sound speed c_L {:.6g}) and moved "
               "{:.6g} m in one step (neighbor skin {:.6g}: neighbours are missed); the timestep "
               "{:.6g} is too large (stable limit {:.6g}), the skin too small (neighbor command) "
               "or the input drives it",
               update->ntimestep, atom->tag[i], x[i][0], x[i][1], x[i][2], vmag, cL_type[type[i]],
               vmag * dt, skin, dt, dt_stable);
  }
}

// largest edge of the (shrink-wrapped) box
double FixDSPHIntegrate::box_extent() const
{
  return std::max(domain->prd[0], std::max(domain->prd[1], domain->prd[2]));
}

void FixDSPHIntegrate::advance_state()
{
  const double dt = update->dt;
  int *mask = atom->mask;
  double *rho = scalar(RHO), *drho = scalar(DRHO), *D = scalar(DAMAGE);
  double **S = tensor(STRESS), **dS = tensor(DSTRESS);
  double **Sr = tensor(RUBBLE), **dSr = tensor(DRUBBLE);
  const bool rubble = model->damaged_stress == DSPH::DamagedStress::Degrade;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    rho[i] += dt * drho[i];
    for (int k = 0; k < 6; ++k) S[i][k] += dt * dS[i][k];
    if (rubble && D[i] > 0.0)
      for (int k = 0; k < 6; ++k) Sr[i][k] += dt * dSr[i][k];
  }
}

void FixDSPHIntegrate::advance_damage(const double *rate_new)
{
  const double dt = update->dt;
  int *mask = atom->mask, *type = atom->type;
  double *D = scalar(DAMAGE), *dD = scalar(DDAMAGE), *rho = scalar(RHO);
  double **S = tensor(STRESS), **Sr = tensor(RUBBLE), **dSr = tensor(DRUBBLE);
  double **dS = tensor(DSTRESS), *drho = scalar(DRHO);
  double *rmass = atom->rmass, *mass = atom->mass;
  const bool rubble = model->damaged_stress == DSPH::DamagedStress::Degrade;
  double *eps_eff = scalar(EPS_EFF), *eps_min = scalar(EPS_MIN), *vol0 = scalar(VOL0);
  const int dim = domain->dimension;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double rate = 0.5 * (dD[i] + rate_new[i]);
    dD[i] = rate_new[i];
    // crack band: the damage the strain of the new state gives
    const DSPH::Material *band = nullptr;
    double D_band = 0.0;
    if (model->handles_type(type[i])) {
      const DSPH::Material &m = model->material_of_type(type[i]);
      if (m.damage.crack_band() && D[i] < 1.0) {
        band = &m;
        // the particle's strength (damage_rates set its threshold): the
        // band's area stays G_f / h_b whatever the strength
        const double eps0 = eps_min[i], ft = eps0 * DSPH::crack_band_modulus(m.K, m.G);
        const double eps_u = std::max(eps0, DSPH::crack_band_ultimate_strain(
            ft, m.damage.Gf, DSPH::crack_band_width(vol0[i], dim)));
        D_band = DSPH::crack_band_update(D[i], eps_eff[i], eps0, eps_u);
      }
    }
    const bool grows = band ? D_band > D[i] : rate > 0.0;
    if (!grows && !(rubble && D[i] > 0.0)) continue;
    const DSPH::Material &mat = model->material_of_type(type[i]);
    const double vol = (rmass ? rmass[i] : mass[type[i]]) / rho[i];
    const double P = mat.pressure(rho[i]);
    // the damaged phase that was there over the step slides where its shear
    // left the friction cone (its trial step was taken in advance_state)
    if (rubble && D[i] > 0.0) {
      double Sr_old[6];
      for (int k = 0; k < 6; ++k) Sr_old[k] = Sr[i][k] - dt * dSr[i][k];
      store->efric_local +=
          vol * D[i] * DSPH::friction_return(Sr[i], Sr_old, P, mat.friction, mat.G);
    }
    if (grows) {
      bool limited = false;
      const double D_old = D[i];
      // the crack band needs no cap: its D does not depend on the step
      D[i] = band ? D_band : DSPH::advance_damage(D[i], rate, dt, max_damage_step, &limited);
      if (limited) store->nlimited_damage++;
      if (D[i] > D_old) {
        // the energy the increment takes out of the acting stress, at the
        // state of the middle of the step: the forces before and after the
        // step act with the old and the new damage, so the scheme's work on
        // the step's strain is that of their mean, and the release that
        // closes the books is the one at the mean strain (booked at the end
        // state, it would miss dD dsigma/dD : de / 2 per increment)
        double S_mid[6], Sr_mid[6];
        for (int k = 0; k < 6; ++k) {
          S_mid[k] = S[i][k] - 0.5 * dt * dS[i][k];
          Sr_mid[k] = Sr[i][k] - (D_old > 0.0 ? 0.5 * dt * dSr[i][k] : 0.0);
        }
        const double P_mid = mat.pressure(rho[i] - 0.5 * dt * drho[i]);
        store->efrac_local += vol *
            (rubble ? DSPH::degrade_transfer(P_mid, S_mid, Sr_mid, D_old, D[i], mat.friction,
                                             mat.K, mat.G)
                    : DSPH::fracture_release_density(P_mid, S_mid, D_old, D[i], mat.K, mat.G));
        // the damaged phase itself takes the new material at the end state
        if (rubble) DSPH::degrade_transfer(P, S[i], Sr[i], D_old, D[i], mat.friction, mat.K, mat.G);
      }
    }
    // nothing intact is left: the stored deviator is the rubble's
    if (rubble && D[i] >= 1.0)
      for (int k = 0; k < 6; ++k) S[i][k] = Sr[i][k];
  }
}

void FixDSPHIntegrate::final_integrate()
{
  const double dth = 0.5 * update->dt;
  double **v = atom->v, **f = atom->f;
  double *rmass = atom->rmass, *mass = atom->mass;
  int *type = atom->type, *mask = atom->mask;

  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit) || (mask[i] & prescribed_bits)) continue;
    const double dtfm = dth / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; ++k) v[i][k] += dtfm * f[i][k];
  }
  store->eval_valid = 1;
  check_sanity("final_integrate");
}

/* ----------------------------------------------------------------------
   stop with a message naming the particle instead of carrying NaNs on
------------------------------------------------------------------------- */

void FixDSPHIntegrate::check_sanity(const char *where)
{
  double **x = atom->x, **v = atom->v;
  double *rho = scalar(RHO), *D = scalar(DAMAGE);
  double **S = tensor(STRESS);
  int *type = atom->type, *mask = atom->mask;
  nopen_local = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    // fast path for the usual case: x * 0 is 0 for finite x and NaN for inf
    // or NaN, so one sum tests x, v and S; rho well inside the band of its
    // type (a margin keeps the decision of the exact test below)
    double z = 0.0;
    for (int k = 0; k < 3; ++k) z += x[i][k] * 0.0 + v[i][k] * 0.0;
    for (int k = 0; k < 6; ++k) z += S[i][k] * 0.0;
    if (z == 0.0 && rho[i] > rho_lo_type[type[i]] && rho[i] < rho_hi_type[type[i]]) continue;
    bool finite = std::isfinite(rho[i]);
    for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(x[i][k]) && std::isfinite(v[i][k]);
    for (int k = 0; k < 6; ++k) finite = finite && std::isfinite(S[i][k]);
    const double ratio = rho[i] / model->material_of_type(type[i]).rho0;
    // a fully damaged particle carries no tension: its density falling
    // below the band is a crack opening (its neighbours move away), not a
    // numerical failure; it must only stay positive
    const bool opening = (D[i] >= 1.0) && ratio < rho_lo;
    if (opening && finite && ratio > 0.0) {
      ++nopen_local;
      continue;
    }
    if (!finite || ratio < rho_lo || ratio > rho_hi)
      error->one(FLERR,
                 "Fix dsph/integrate: simulation blew up at step {} ({}): particle {} at "
                 "({:.6g} {:.6g} {:.6g}) has rho/rho0 = {:.6g} (allowed {} to {}), |v| = {:.6g}; "
                 "reduce the timestep (stable limit {:.6g}) or check the input",
                 update->ntimestep, where, atom->tag[i], x[i][0], x[i][1], x[i][2], ratio,
                 rho_lo, rho_hi,
                 std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]),
                 dt_stable);
  }
}

/* ----------------------------------------------------------------------
   dt <= cfl h / (c_L + |v|), global minimum
------------------------------------------------------------------------- */

double FixDSPHIntegrate::stable_timestep()
{
  double dtmin = 1.0e300;
  double **v = atom->v;
  int *type = atom->type, *mask = atom->mask;
  const double h = model->h;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double c = model->material_of_type(type[i]).longitudinal_speed();
    const double vmag = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    dtmin = std::min(dtmin, cfl * h / (c + vmag));
  }
  double all;
  MPI_Allreduce(&dtmin, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  // an empty group has no limit of its own: keep the current timestep
  return (all < 1.0e299) ? all : update->dt;
}

void FixDSPHIntegrate::end_of_step()
{
  // each particle's share of the viscous dissipation of its pairs, for the
  // per-group sums of compute dsph/energy
  double *evisc = scalar(EVISC);
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i)
    if (mask[i] & groupbit) evisc[i] += update->dt * pair->viscous_dissipation_rate(i);
  // work of the viscous force over the final half kick, with the velocity
  // at the middle of the interval that force acts over (second order); here
  // and not in final_integrate so that prescribed (ground) velocities count
  power_prev = pair->viscous_power(atom->v);
  store->ediss_local += 0.5 * update->dt * power_prev;
  // a runaway that escaped the per-particle check still must not stall
  // the binning of an ever larger shrink-wrapped box
  const double extent = box_extent();
  if (box_setup > 0.0 && extent > 1000.0 * box_setup)
    error->all(FLERR,
               "Fix dsph/integrate: the simulation box grew from {:.6g} to {:.6g} m (x1000) since "
               "the start of the run at step {}: particles run away; reduce the timestep, or use "
               "fixed boundaries ('boundary f f p') with 'thermo_modify lost ignore' for fragments",
               box_setup, extent, update->ntimestep);
  if (!auto_dt) return;
  dt_stable = stable_timestep();
  reset_dt_global(dt_stable);
}

// say so when the damage cap changed the result of this run
void FixDSPHIntegrate::post_run()
{
  double **vend = tensor(V_END), **v = atom->v;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int k = 0; k < 3; ++k) vend[i][k] = v[i][k];

  const bigint n = count_limited() - nlimited_run_start;
  if (n > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix dsph/integrate: the damage increment was capped (max_damage_step {}) in "
                   "{} particle-steps of this run; there D lags the Grady-Kipp law: use a smaller "
                   "timestep", max_damage_step, n);
}

double FixDSPHIntegrate::compute_scalar()
{
  return dt_stable;
}

double FixDSPHIntegrate::compute_vector(int n)
{
  if (n == 0) return dt_stable;
  if (n == 1) return (double) count_limited();
  if (n == 2) return update->atime + (update->ntimestep - update->atimestep) * update->dt;
  if (n == 3) return dissipated_energy();
  if (n == 4) return fracture_energy();
  if (n == 6) return friction_energy();
  bigint nopen = 0;
  MPI_Allreduce(&nopen_local, &nopen, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return (double) nopen;
}

// the sums are read between runs too, where the state fix may be gone
double FixDSPHIntegrate::fracture_energy()
{
  double all = 0.0;
  MPI_Allreduce(&state_fix()->efrac_local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

double FixDSPHIntegrate::friction_energy()
{
  double all = 0.0;
  MPI_Allreduce(&state_fix()->efric_local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

double FixDSPHIntegrate::dissipated_energy()
{
  double all = 0.0;
  MPI_Allreduce(&state_fix()->ediss_local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

