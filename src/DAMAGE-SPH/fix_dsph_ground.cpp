// DAMAGE-SPH: fix dsph/ground -- prescribed ground motion and the work it does.
//
// Where in the step (Verlet, fix dsph/integrate defined BEFORE this fix):
//
//   initial_integrate  dsph/integrate: v_half = v + dt/2 a, x += dt v_half,
//                      v_eval = v_half
//                      this fix:  du = u_g(t_n+1) - u_g(t_n)
//                                 W_old = sum_g f_g . du  (f is still the
//                                 complete force of the previous step)
//                                 x = x_ref + u_g(t_n+1), v = v_g(t_n+1),
//                                 v_eval = du / dt for the group
//   force              pair dsph/solid: rates with v_eval (the half-step
//                      velocity; for the ground the one consistent with its
//                      displacement), forces at the new positions and state
//   post_force         other fixes (gravity, ...) complete f
//   final_integrate    dsph/integrate: v = v_half + dt/2 a
//                      this fix:  v = v_g(t_n+1); W_new = sum_g f_g . du
//                                 W += 1/2 M_g (|v_g(t_n+1)|^2 - |v_g(t_n)|^2)
//                                      - (W_old + W_new) / 2
//
// The constraint injects the power P = sum_g (m_g a_g - f_g) . v_g.  Its
// inertial part integrates exactly to the change of the ground layer's
// kinetic energy (all ground particles share v_g); the force part is the
// work of the step-averaged force over the exact displacement of the step.
// With it W = d(KE + E_elastic + PE) + E_dissipated holds to the accuracy
// of the time integration (doc/validation/forcing.md).

#include "fix_dsph_ground.h"

#include "dsph_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "dsph_args.h"
#include "dsph_compat.h"
#include "dsph_restart.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
const char *const dir_names[3] = {"x", "y", "z"};
constexpr int NVECTOR = 13;    // W, R(3), u(3), v(3), a(3)
constexpr double RESTART_TAG = 20260102.0;    // record with per-rank partial sums

int direction_of(const char *s)
{
  if (strcmp(s, "x") == 0) return 0;
  if (strcmp(s, "y") == 0) return 1;
  if (strcmp(s, "z") == 0) return 2;
  return -1;
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixDSPHGround::FixDSPHGround(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), mstyle(SINE), amplitude_kind(ACCELERATION), start_steady(0),
    file_format(-1), scale(1.0), baseline_linear(0), warned_end(0), xref(nullptr), time_fix(0.0),
    work_local(0.0), work_old(0.0), time_old(0.0), stepped(0), integrator(nullptr)
{
  const char *usage =
      "fix ID group dsph/ground sine x|y|z A f phi [x|y|z A f phi ...] "
      "[amplitude acceleration|velocity|displacement] [start rest|steady]  or  "
      "fix ID group dsph/ground file path [format at2|columns] [scale s] "
      "[baseline none|linear] [map x|y|z ...]";
  if (narg < 4) error->all(FLERR, "Illegal fix dsph/ground command: expected '{}'", usage);

  for (int c = 0; c < 3; ++c) {
    active[c] = 0;
    user_amp[c] = freq[c] = user_phase[c] = 0.0;
    acc_amp[c] = omega[c] = acc_phase[c] = 0.0;
    comp_of_dir[c] = -1;
    step_du[c] = step_vhalf[c] = vel_eval[c] = 0.0;
  }

  int iarg = 3;
  bool have_map = false;
  std::vector<int> map_dirs;
  if (strcmp(arg[iarg], "sine") == 0) {
    mstyle = SINE;
    ++iarg;
    parse_sine(narg, arg, iarg);
  } else if (strcmp(arg[iarg], "file") == 0) {
    mstyle = FILE_RECORD;
    if (iarg + 2 > narg)
      error->all(FLERR, "Fix dsph/ground: style file needs the path of an accelerogram file");
    file_path = arg[iarg + 1];
    iarg += 2;
  } else
    error->all(FLERR, "Fix dsph/ground: unknown style '{}' (allowed: sine, file); usage: {}",
               arg[iarg], usage);

  const char *stylename = (mstyle == SINE) ? "sine" : "file";
  auto only_for = [&](int wanted, const char *kw) {
    if (mstyle != wanted)
      error->all(FLERR, "Fix dsph/ground: keyword {} is not allowed with style {} (it is for style {})",
                 kw, stylename, wanted == SINE ? "sine" : "file");
  };
  auto need = [&](int n, const char *what) {
    if (iarg + n >= narg)
      error->all(FLERR, "Fix dsph/ground: keyword {} needs {}", arg[iarg], what);
  };

  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "amplitude") {
      only_for(SINE, "amplitude");
      need(1, "acceleration, velocity or displacement");
      const std::string v = arg[iarg + 1];
      if (v == "acceleration")
        amplitude_kind = ACCELERATION;
      else if (v == "velocity")
        amplitude_kind = VELOCITY;
      else if (v == "displacement")
        amplitude_kind = DISPLACEMENT;
      else
        error->all(FLERR,
                   "Fix dsph/ground: amplitude must be acceleration, velocity or displacement, "
                   "got '{}'", v);
      iarg += 2;
    } else if (kw == "start") {
      only_for(SINE, "start");
      need(1, "rest or steady");
      const std::string v = arg[iarg + 1];
      if (v == "rest")
        start_steady = 0;
      else if (v == "steady")
        start_steady = 1;
      else
        error->all(FLERR, "Fix dsph/ground: start must be rest or steady, got '{}'", v);
      iarg += 2;
    } else if (kw == "format") {
      only_for(FILE_RECORD, "format");
      need(1, "at2 or columns");
      const std::string v = arg[iarg + 1];
      if (v == "at2")
        file_format = 0;
      else if (v == "columns")
        file_format = 1;
      else
        error->all(FLERR, "Fix dsph/ground: format must be at2 or columns, got '{}'", v);
      iarg += 2;
    } else if (kw == "scale") {
      only_for(FILE_RECORD, "scale");
      need(1, "a factor");
      scale = DSPHArgs::number(error, FLERR, "Fix dsph/ground", "scale", arg[iarg + 1]);
      if (scale == 0.0)
        error->all(FLERR, "Fix dsph/ground: scale must be a finite non-zero number, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "baseline") {
      only_for(FILE_RECORD, "baseline");
      need(1, "none or linear");
      const std::string v = arg[iarg + 1];
      if (v == "none")
        baseline_linear = 0;
      else if (v == "linear")
        baseline_linear = 1;
      else
        error->all(FLERR, "Fix dsph/ground: baseline must be none or linear, got '{}'", v);
      iarg += 2;
    } else if (kw == "map") {
      only_for(FILE_RECORD, "map");
      if (have_map) error->all(FLERR, "Fix dsph/ground: keyword map given twice");
      have_map = true;
      ++iarg;
      while (iarg < narg && direction_of(arg[iarg]) >= 0) {
        const int d = direction_of(arg[iarg]);
        for (int prev : map_dirs)
          if (prev == d)
            error->all(FLERR, "Fix dsph/ground: map names direction {} twice", arg[iarg]);
        map_dirs.push_back(d);
        ++iarg;
      }
      if (map_dirs.empty())
        error->all(FLERR,
                   "Fix dsph/ground: keyword map needs 1 to 3 directions (x, y, z), one per "
                   "record component, got '{}'", iarg < narg ? arg[iarg] : "nothing");
    } else
      error->all(FLERR,
                 "Fix dsph/ground: unknown keyword '{}' for style {} (allowed: {})", kw, stylename,
                 mstyle == SINE ? "amplitude, start" : "format, scale, baseline, map");
  }

  const int dim = domain->dimension;
  if (mstyle == SINE) {
    for (int c = 0; c < 3; ++c) {
      if (!active[c]) continue;
      if (c == 2 && dim == 2 && user_amp[c] != 0.0)
        error->all(FLERR, "Fix dsph/ground: sine z with a non-zero amplitude in a 2d simulation");
      omega[c] = 2.0 * M_PI * freq[c];
      // the user's sinusoid describes the named quantity; the acceleration
      // is a(t) = acc_amp sin(omega t + acc_phase) in every case
      if (amplitude_kind == ACCELERATION) {
        acc_amp[c] = user_amp[c];
        acc_phase[c] = user_phase[c];
      } else if (amplitude_kind == VELOCITY) {    // v = A sin -> a = A w cos
        acc_amp[c] = user_amp[c] * omega[c];
        acc_phase[c] = user_phase[c] + 0.5 * M_PI;
      } else {    // u = A sin -> a = -A w^2 sin
        acc_amp[c] = user_amp[c] * omega[c] * omega[c];
        acc_phase[c] = user_phase[c] + M_PI;
      }
    }
  } else {
    if (file_format < 0) {
      // by extension: .at2 (any case) is PEER, anything else columns
      std::string ext = file_path.size() >= 4 ? file_path.substr(file_path.size() - 4) : "";
      for (auto &ch : ext) ch = (char) std::tolower((unsigned char) ch);
      file_format = (ext == ".at2") ? 0 : 1;
    }
    read_record();
    const int ncomp = motion.components();
    if (!have_map)
      for (int k = 0; k < ncomp; ++k) map_dirs.push_back(k);
    if ((int) map_dirs.size() > ncomp)
      error->all(FLERR,
                 "Fix dsph/ground: map names {} direction(s) but {} has {} acceleration "
                 "component(s)", map_dirs.size(), file_path, ncomp);
    if (have_map && (int) map_dirs.size() < ncomp && comm->me == 0)
      error->warning(FLERR,
                     "Fix dsph/ground: {} has {} components, map uses the first {}; the others "
                     "are ignored", file_path, ncomp, map_dirs.size());
    for (size_t k = 0; k < map_dirs.size(); ++k) {
      if (map_dirs[k] == 2 && dim == 2)
        error->all(FLERR, "Fix dsph/ground: map drives direction z in a 2d simulation");
      comp_of_dir[map_dirs[k]] = (int) k;
    }
  }

  // outputs
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extscalar = 1;
  extvector = -1;
  extlist = new int[NVECTOR];
  for (int k = 0; k < NVECTOR; ++k) extlist[k] = (k < 4) ? 1 : 0;
  peratom_flag = 1;
  size_peratom_cols = 3;
  peratom_freq = 1;

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; ++i) reference_position(i);

  // what the motion is, in numbers, for the log
  if (comm->me == 0) {
    std::string msg = fmt::format("fix {} dsph/ground: ", id);
    if (mstyle == SINE) {
      msg += fmt::format("sine, amplitude given as {}, start {}\n",
                         amplitude_kind == ACCELERATION ? "acceleration"
                             : amplitude_kind == VELOCITY ? "velocity" : "displacement",
                         start_steady ? "steady" : "rest");
      for (int c = 0; c < 3; ++c) {
        if (!active[c]) continue;
        const double w = omega[c], A = acc_amp[c];
        msg += fmt::format(
            "  {}: a = {:.6g} m/s^2 * sin(2 pi {:.6g} Hz t + {:.6g}); steady velocity amplitude "
            "{:.6g} m/s, displacement amplitude {:.6g} m",
            dir_names[c], A, freq[c], acc_phase[c], A / w, A / (w * w));
        if (!start_steady)
          msg += fmt::format("; from rest: mean drift velocity {:.6g} m/s",
                             A / w * std::cos(acc_phase[c]));
        msg += "\n";
      }
    } else {
      msg += fmt::format("record {} ({}), {} samples, t = {:.6g} .. {:.6g} s, scale {}, "
                         "baseline {}\n",
                         file_path, file_format == 0 ? "PEER .AT2, g" : "columns, m/s^2",
                         motion.size(), motion.start_time(), motion.end_time(), scale,
                         baseline_linear ? "linear" : "none");
      for (int c = 0; c < 3; ++c) {
        const int k = comp_of_dir[c];
        if (k < 0) continue;
        const DSPH::PeakValue pa = motion.peak_acceleration(k), pv = motion.peak_velocity(k),
                              pd = motion.peak_displacement(k);
        msg += fmt::format(
            "  {} <- component {}: PGA {:.6g} m/s^2 at {:.4g} s, PGV {:.6g} m/s at {:.4g} s, "
            "PGD {:.6g} m at {:.4g} s, end v {:.6g} m/s, u {:.6g} m\n",
            dir_names[c], k + 1, pa.value, pa.time, pv.value, pv.time, pd.value, pd.time,
            motion.final_velocity(k), motion.final_displacement(k));
      }
    }
    utils::logmesg(lmp, msg);
  }
}

/* ---------------------------------------------------------------------- */

FixDSPHGround::~FixDSPHGround()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(xref);
  delete[] extlist;
  extlist = nullptr;
}

int FixDSPHGround::setmask()
{
  // PRE_EXCHANGE / PRE_FORCE only so that LAMMPS calls their setup_ variants
  return INITIAL_INTEGRATE | FINAL_INTEGRATE | PRE_EXCHANGE | PRE_FORCE;
}

/* ----------------------------------------------------------------------
   sine x A f phi [y A f phi] [z A f phi]
------------------------------------------------------------------------- */

void FixDSPHGround::parse_sine(int narg, char **arg, int &iarg)
{
  int ncomp = 0;
  while (iarg < narg && direction_of(arg[iarg]) >= 0) {
    const int c = direction_of(arg[iarg]);
    if (active[c]) error->all(FLERR, "Fix dsph/ground: sine component {} given twice", arg[iarg]);
    int nval = 0;
    while (nval < 3 && iarg + 1 + nval < narg && DSPHArgs::looks_numeric(arg[iarg + 1 + nval]))
      ++nval;
    if (nval != 3)
      error->all(FLERR,
                 "Fix dsph/ground: sine component {} needs 3 numbers (amplitude, frequency [Hz], "
                 "phase [rad]), got {}", arg[iarg], nval);
    const std::string name = std::string("sine ") + arg[iarg];
    const char *cmd = "Fix dsph/ground";
    user_amp[c] = DSPHArgs::number(error, FLERR, cmd, name + " amplitude", arg[iarg + 1]);
    freq[c] = DSPHArgs::number(error, FLERR, cmd, name + " frequency", arg[iarg + 2]);
    user_phase[c] = DSPHArgs::number(error, FLERR, cmd, name + " phase", arg[iarg + 3]);
    if (!(freq[c] > 0.0))
      error->all(FLERR, "Fix dsph/ground: sine {}: frequency must be > 0 Hz, got {}", arg[iarg],
                 arg[iarg + 2]);
    active[c] = 1;
    ++ncomp;
    iarg += 4;
  }
  if (ncomp == 0)
    error->all(FLERR,
               "Fix dsph/ground: style sine needs at least one component 'x|y|z A f phi', got "
               "'{}'", iarg < narg ? arg[iarg] : "nothing");
}

/* ----------------------------------------------------------------------
   rank 0 reads and checks the record, everyone gets the samples or the
   same error
------------------------------------------------------------------------- */

void FixDSPHGround::read_record()
{
  const char *fmtname = file_format == 0 ? "at2" : "columns";
  std::string err;
  DSPH::AccelerationRecord rec;
  if (comm->me == 0) {
    std::ifstream in(file_path.c_str());
    if (!in) {
      err = fmt::format("cannot open accelerogram file {}: {}", file_path, utils::getsyserror());
    } else {
      try {
        rec = (file_format == 0) ? DSPH::read_peer_at2(in) : DSPH::read_acceleration_columns(in);
      } catch (DSPH::InputError &e) {
        err = fmt::format("accelerogram file {} (format {}), line {}: {}", file_path, fmtname,
                          e.line, e.detail);
      } catch (std::exception &e) {
        err = fmt::format("accelerogram file {} (format {}): {}", file_path, fmtname, e.what());
      }
      if (err.empty() && rec.size() < 2)
        err = fmt::format("accelerogram file {} (format {}): at least 2 samples are needed, "
                          "found {}", file_path, fmtname, rec.size());
    }
  }
  int n = err.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (n) {
    err.resize(n);
    MPI_Bcast(&err[0], n, MPI_CHAR, 0, world);
    error->all(FLERR, "Fix dsph/ground: {}", err);
  }

  long nsamp = rec.size();
  int ncomp = rec.components();
  double units = rec.units_to_si;
  MPI_Bcast(&nsamp, 1, MPI_LONG, 0, world);
  MPI_Bcast(&ncomp, 1, MPI_INT, 0, world);
  MPI_Bcast(&units, 1, MPI_DOUBLE, 0, world);
  rec.time.resize(nsamp);
  rec.accel.resize(ncomp);
  MPI_Bcast(rec.time.data(), (int) nsamp, MPI_DOUBLE, 0, world);
  for (int c = 0; c < ncomp; ++c) {
    rec.accel[c].resize(nsamp);
    MPI_Bcast(rec.accel[c].data(), (int) nsamp, MPI_DOUBLE, 0, world);
  }
  rec.units_to_si = units;

  try {
    motion = DSPH::GroundMotion(rec, scale,
                                baseline_linear ? DSPH::Baseline::Linear : DSPH::Baseline::None);
  } catch (std::exception &e) {
    error->all(FLERR, "Fix dsph/ground: accelerogram file {}: {}", file_path, e.what());
  }
}

/* ----------------------------------------------------------------------
   a, v and u = x - x_ref of the ground at time t since the fix was defined
------------------------------------------------------------------------- */

void FixDSPHGround::ground_state(double t, double *a, double *v, double *u) const
{
  for (int c = 0; c < 3; ++c) a[c] = v[c] = u[c] = 0.0;
  if (mstyle == SINE) {
    for (int c = 0; c < 3; ++c) {
      if (!active[c]) continue;
      const double A = acc_amp[c], w = omega[c], p = acc_phase[c];
      const double s = std::sin(w * t + p), co = std::cos(w * t + p);
      const double s0 = std::sin(p), c0 = std::cos(p);
      a[c] = A * s;
      if (start_steady) {
        // closed-form steady sinusoid, displacement relative to t = 0
        v[c] = -A / w * co;
        u[c] = -A / (w * w) * (s - s0);
      } else {
        // from rest: v(0) = 0, u(0) = 0
        v[c] = A / w * (c0 - co);
        u[c] = A / w * c0 * t - A / (w * w) * (s - s0);
      }
    }
  } else {
    for (int c = 0; c < 3; ++c) {
      const int k = comp_of_dir[c];
      if (k >= 0) motion.evaluate(k, t, a[c], v[c], u[c]);
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixDSPHGround::init()
{
  integrator = DSPHCompat::find_fix_by_style(modify, "dsph/integrate");
  if (!integrator)
    error->all(FLERR, "Fix dsph/ground {} requires fix dsph/integrate (defined before it)", id);
  if (!state.bind(atom))
    error->all(FLERR, "Fix dsph/ground {}: the per-particle state of dsph/solid is missing", id);
  int iself = -1, iint = -1, i = 0;
  for (Fix *fix : DSPHCompat::fix_list(modify)) {
    if (fix == this) iself = i;
    if (fix == integrator) iint = i;
    ++i;
  }
  if (iint > iself)
    error->all(FLERR,
               "Fix dsph/ground {} must be defined after fix dsph/integrate {}: it overwrites "
               "the ground particles' x and v after dsph/integrate has advanced them",
               id, integrator->id);

  const bigint n = group->count(igroup);
  if (n == 0 && comm->me == 0)
    error->warning(FLERR, "Fix dsph/ground {}: group {} has no atoms, the fix does nothing", id,
                   group->names[igroup]);

  // ground particles must be integrated by dsph/integrate, or their density
  // and stress would not evolve
  bigint nout = 0, all = 0;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((mask[i] & groupbit) && !(mask[i] & integrator->groupbit)) ++nout;
  MPI_Allreduce(&nout, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix dsph/ground {}: {} atom(s) of group {} are not in the group of fix "
                   "dsph/integrate {}: their density and stress do not evolve",
                   id, all, group->names[igroup], integrator->id);
}

/* ----------------------------------------------------------------------
   put the group at the prescribed state before the setup force computation
------------------------------------------------------------------------- */

void FixDSPHGround::setup_pre_exchange()
{
  set_state(true);
}

void FixDSPHGround::setup_pre_force(int)
{
  // before the first step v_eval is the ground velocity at t = 0 (what
  // dsph/integrate's setup_pre_force copies from v, set here in case it did
  // not); later it is the half-step velocity of the last step, which
  // dsph/integrate keeps between runs and in restart files
  if (time_fix != 0.0) return;
  double a[3], v[3], u[3];
  ground_state(time_fix, a, v, u);
  double **ve = state.tensor(DSPHState::V_EVAL);
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; ++k) ve[i][k] = v[k];
}

void FixDSPHGround::setup(int) {}

void FixDSPHGround::set_state(bool positions)
{
  double a[3], vg[3], u[3];
  ground_state(time_fix, a, vg, u);
  double **x = atom->x, **v = atom->v;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (positions) {
      double xn[3] = {xref[i][0] + u[0], xref[i][1] + u[1], xref[i][2] + u[2]};
      domain->remap_near(xn, x[i]);
      x[i][0] = xn[0];
      x[i][1] = xn[1];
      x[i][2] = xn[2];
    }
    for (int k = 0; k < 3; ++k) v[i][k] = vg[k];
  }
}

/* ---------------------------------------------------------------------- */

void FixDSPHGround::initial_integrate(int)
{
  const double dt = update->dt;
  double a[3], vo[3], uo[3], vn[3], un[3];
  ground_state(time_fix, a, vo, uo);
  ground_state(time_fix + dt, a, vn, un);
  for (int k = 0; k < 3; ++k) {
    step_du[k] = un[k] - uo[k];
    step_vhalf[k] = step_du[k] / dt;
  }
  // work of the forces on the ground over the step's displacement, with the
  // forces of the start of the step: f is still the complete force of the
  // previous step (or of the setup)
  double **f = atom->f;
  int *mask = atom->mask;
  double p = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (mask[i] & groupbit)
      p += f[i][0] * step_du[0] + f[i][1] * step_du[1] + f[i][2] * step_du[2];
  work_old = p;
  time_old = time_fix;
  stepped = 1;

  time_fix += dt;
  set_state(true);
  // the velocity dsph/solid evaluates the rates with: the half-step velocity
  // of dsph/integrate's scheme, consistent with the prescribed displacement
  double **ve = state.tensor(DSPHState::V_EVAL);
  for (int i = 0; i < atom->nlocal; ++i)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; ++k) ve[i][k] = step_vhalf[k];

  if (mstyle == FILE_RECORD && !warned_end && time_fix > motion.end_time()) {
    warned_end = 1;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix dsph/ground {}: the record {} ends at t = {:.6g} s; from here on the "
                     "ground coasts with v = ({:.6g} {:.6g} {:.6g}) m/s",
                     id, file_path, motion.end_time(), vn[0], vn[1], vn[2]);
  }
}

void FixDSPHGround::final_integrate()
{
  set_state(false);

  double a[3], vn[3], vo[3], u[3];
  ground_state(time_fix, a, vn, u);
  ground_state(time_old, a, vo, u);
  double **f = atom->f;
  double *rmass = atom->rmass, *mass = atom->mass;
  int *mask = atom->mask, *type = atom->type;
  double p = 0.0, m = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    p += f[i][0] * step_du[0] + f[i][1] * step_du[1] + f[i][2] * step_du[2];
    m += rmass ? rmass[i] : mass[type[i]];
  }
  const double dke = 0.5 * m *
      ((vn[0] * vn[0] + vn[1] * vn[1] + vn[2] * vn[2]) - (vo[0] * vo[0] + vo[1] * vo[1] + vo[2] * vo[2]));
  work_local += dke - 0.5 * (work_old + p);
}

/* ---------------------------------------------------------------------- */

double FixDSPHGround::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&work_local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// 0: work; 1-3: sum of atom->f over the group (force the rest of the system,
// and body forces, exert on the ground layer); 4-6: displacement x - x_ref;
// 7-9: velocity; 10-12: acceleration of the ground
double FixDSPHGround::compute_vector(int n)
{
  if (n == 0) return compute_scalar();
  if (n >= 1 && n <= 3) {
    double **f = atom->f;
    int *mask = atom->mask;
    double s = 0.0, all = 0.0;
    for (int i = 0; i < atom->nlocal; ++i)
      if (mask[i] & groupbit) s += f[i][n - 1];
    MPI_Allreduce(&s, &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
  }
  double a[3], v[3], u[3];
  ground_state(time_fix, a, v, u);
  if (n >= 4 && n <= 6) return u[n - 4];
  if (n >= 7 && n <= 9) return v[n - 7];
  if (n >= 10 && n <= 12) return a[n - 10];
  return 0.0;
}

/* ----------------------------------------------------------------------
   the velocity of the ground in the current step, as dsph/solid sees it
   (v_eval of the ground particles): du/dt of the step; before the first
   step v_g(0); after read_restart, before the first step of the new
   instance, du/dt of the last step (u(t) - u(t - dt))/dt with the current dt
------------------------------------------------------------------------- */

void *FixDSPHGround::extract(const char *name, int &dim)
{
  if (strcmp(name, "v_eval") != 0) return nullptr;
  dim = 1;
  if (stepped) {
    for (int k = 0; k < 3; ++k) vel_eval[k] = step_vhalf[k];
  } else if (time_fix == 0.0 || time_fix < update->dt) {
    double a[3], u[3];
    ground_state(time_fix, a, vel_eval, u);
  } else {
    const double dt = update->dt;
    double a[3], v[3], un[3], uo[3];
    ground_state(time_fix, a, v, un);
    ground_state(time_fix - dt, a, v, uo);
    for (int k = 0; k < 3; ++k) vel_eval[k] = (un[k] - uo[k]) / dt;
  }
  return vel_eval;
}

/* ----------------------------------------------------------------------
   per-atom reference positions (unwrapped position at t = 0)
------------------------------------------------------------------------- */

void FixDSPHGround::reference_position(int i)
{
  if (!(atom->mask[i] & groupbit)) {
    xref[i][0] = xref[i][1] = xref[i][2] = 0.0;
    return;
  }
  domain->unmap(atom->x[i], atom->image[i], xref[i]);
  // an atom created later joins the ground where it is now
  double a[3], v[3], u[3];
  ground_state(time_fix, a, v, u);
  for (int k = 0; k < 3; ++k) xref[i][k] -= u[k];
}

void FixDSPHGround::grow_arrays(int nmax)
{
  memory->grow(xref, nmax, 3, "dsph/ground:xref");
  array_atom = xref;
}

void FixDSPHGround::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < 3; ++k) xref[j][k] = xref[i][k];
}

void FixDSPHGround::set_arrays(int i)
{
  reference_position(i);
}

int FixDSPHGround::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < 3; ++k) buf[k] = xref[i][k];
  return 3;
}

int FixDSPHGround::unpack_exchange(int i, double *buf)
{
  for (int k = 0; k < 3; ++k) xref[i][k] = buf[k];
  return 3;
}

int FixDSPHGround::pack_restart(int i, double *buf)
{
  buf[0] = 4;
  for (int k = 0; k < 3; ++k) buf[k + 1] = xref[i][k];
  return 4;
}

void FixDSPHGround::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; ++i) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != 4)
    error->one(FLERR, "Fix dsph/ground {}: per-atom restart data has {} values, expected 3", id,
               static_cast<int>(extra[nlocal][m]) - 1);
  for (int k = 0; k < 3; ++k) xref[nlocal][k] = extra[nlocal][m + 1 + k];
}

int FixDSPHGround::size_restart(int)
{
  return 4;
}

int FixDSPHGround::maxsize_restart()
{
  return 4;
}

void FixDSPHGround::write_restart(FILE *fp)
{
  const double work = compute_scalar();
  const std::vector<double> parts = DSPHRestart::gather_partials(world, &work_local, 1);
  if (comm->me == 0) {
    std::vector<double> list = {RESTART_TAG, time_fix, work, (double) mstyle};
    list.insert(list.end(), parts.begin(), parts.end());
    int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixDSPHGround::restart(char *buf)
{
  auto *list = (double *) buf;
  if (list[0] != RESTART_TAG)
    error->all(FLERR, "Fix dsph/ground {}: restart file was written by an incompatible version", id);
  time_fix = list[1];
  DSPHRestart::restore_partials(world, list + 4, 1, &list[2], &work_local);
  if (static_cast<int>(list[3]) != mstyle && comm->me == 0)
    error->warning(FLERR,
                   "Fix dsph/ground {}: the restart file was written with style {}, the input "
                   "now gives style {}; the motion continues at t = {:.6g} s with the new style",
                   id, static_cast<int>(list[3]) == SINE ? "sine" : "file",
                   mstyle == SINE ? "sine" : "file", time_fix);
}

double FixDSPHGround::memory_usage()
{
  return (double) atom->nmax * 3 * sizeof(double);
}
