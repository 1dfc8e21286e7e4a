/* -*- c++ -*- DAMAGE-SPH: pair_style dsph/solid
   SPH sums of elastic-solid dynamics (Gray, Monaghan & Swift 2001) over a
   half (default) or full neighbour list, in two passes per step: (1) the
   rate pass, density rate and velocity gradient -> stress and damage rates,
   which fix dsph/integrate calls from pre_force and applies; (2) compute():
   stress divergence of the current state with artificial viscosity and
   artificial stress; Grady-Kipp damage degrades the tensile principal
   stresses. The per-particle state is found by name (dsph_state.h); this
   style never changes it, so run 0, rerun and write_dump are safe. */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dsph/solid,PairDSPHSolid);
// clang-format on
#else

#ifndef LMP_PAIR_DSPH_SOLID_H
#define LMP_PAIR_DSPH_SOLID_H

#include "pair.h"

#include "dsph_damaged_stress.h"
#include "dsph_kernel.h"
#include "dsph_material.h"
#include "dsph_state.h"

#include <vector>

namespace LAMMPS_NS {

class PairDSPHSolid : public Pair {
 public:
  PairDSPHSolid(class LAMMPS *);
  ~PairDSPHSolid() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // for fix dsph/integrate: the rate pass (forward comm, pass 1, reverse
  // comm, dS/dt into the state)
  void rate_pass();

  // for fix dsph/integrate and the computes
  bool handles_type(int itype) const { return map && map[itype] >= 0; }
  const DSPH::Material &material_of_type(int itype) const { return materials[map[itype]]; }
  double smoothing_length() const { return h; }
  double particle_spacing() const { return dx; }
  bool artificial_stress_on() const { return art_eps > 0.0; }
  DSPH::DamagedStress damaged_stress() const { return damage_model; }
  // explicit Weibull flaws: their seed, 0 for the deterministic threshold
  bigint flaws_seed() const { return flaws ? flaw_seed : 0; }
  // per particle (owned): half of the artificial-viscosity dissipation rate
  // of each of its pairs in the last force pass
  double viscous_dissipation_rate(int i) const
  {
    return (visc_alpha > 0.0 || visc_beta > 0.0) ? fvisc[i][3] : 0.0;
  }
  enum { ART_STANDARD, ART_DISSIPATIVE, ART_SHIFTED };
  // rate at which artificial viscosity (and the dissipative artificial
  // stress) removes energy, -sum_i F_visc,i . v_i over this rank's
  // particles, with the forces of the last compute
  double viscous_power(double **v) const;

 protected:
  // settings
  double dx, hfac, h, cut_global;
  DSPH::KernelType kernel_type;
  double visc_alpha, visc_beta;
  double art_eps;
  int art_n;
  int art_mode;    // ART_STANDARD, ART_DISSIPATIVE or ART_SHIFTED (see the pair-style page)
  DSPH::DamagedStress damage_model;    // the stress a damaged particle carries
  int flaws;
  int full_list;    // full neighbour list: each pair twice, no reverse communication
  int vgrad_correct;    // velocity gradient times the inverse kernel moment (exact for linear v)
  int vgrad_adjoint;    // velocity gradient with the weights m_j / rho_i: the adjoint of the
                        // momentum equation's divergence (energy-consistent at any density)
  int form_corrected;   // formulation corrected: corrected gradient in rates and forces (dual pair)
  int need_moment;      // the rate pass sums the kernel moment B (vgrad or formulation corrected)
  bigint nsingular;     // owned particles whose B was not inverted in the last force pass
  int singular_warned;  // the setup warning about such particles was printed
  bigint flaw_seed;

  std::vector<DSPH::Material> materials;
  DSPHState::View state;

  // per-particle work arrays (owned + ghost)
  int nmax;
  double **sig_rho2;    // damaged stress / rho^2 at the evaluation state
  double **art;         // artificial stress tensor R (in-plane in 2D)
  double **vgrad;       // velocity gradient, row major 3x3
  double **vmoment;     // kernel moment sum V_j (x_j - x_i) (x) grad_i W, row major 3x3
  double **fvisc;       // artificial-viscosity (and dissipative artificial-stress) part of the
                        // force, and [3] the particle's share of the viscous dissipation rate
  double **bcorr;       // formulation corrected: C = B^-T at the force positions (identity if singular)
  double **amat;        // formulation corrected: sigma C (damaged total stress), row major 3x3
  // per particle once per pass instead of per pair
  double **xhalf;       // half-step position x - dt/2 v_eval (rate pass)
  double *pmass;        // mass
  double *pvol;         // m / rho (rate pass)
  int *art_active;      // artificial stress R != 0 (under tension)
  double *art_fref;     // artstress shifted: (W(mean spacing)/W(dx))^n of the state
  int *pmat;            // material index (map of the type), -1 for none
  double *pcL;          // longitudinal sound speed of the material
  std::vector<double> mat_cL;    // per material
  int comm_stage;       // which fields pack_forward_comm sends
  int reverse_stage;    // which fields pack_reverse_comm sends
  bool rates_fresh;     // the rate pass of this step has sent v_eval to the ghosts
  bigint state_sent_step;     // step of the last forward comm of the state (rho, S, D)
  bigint state_sent_build;    // neighbor->lastcall at that comm (the ghosts it went to)

  void allocate();
  void grow_work(int);
  void destroy_work();
  void read_materials(const char *file, std::vector<DSPH::Material> &out);
  template <class Shape, int DIM, int NEWTON, int FULL, int CORR> void eval_rates();
  template <class Shape, int DIM, int NEWTON, int FULL, int VISC, int ART, int FORM>
  void eval_forces();
  template <class Shape, int DIM, int NEWTON, int FULL> void eval_moment();
  template <class Shape, int DIM> void moment_dim();
  template <class Shape> void moment_pass();
  template <class Shape> void rates_for();
  template <class Shape> void forces_of_state(bool fresh);
  template <class Shape, int DIM> void rates_dim();
  template <class Shape, int DIM> void forces_dim(bool visc);
  template <class Shape, int DIM, int NEWTON, int FULL> void forces_for(bool visc, int artflag);
  void particle_stresses(int nall);
  void particle_rates();
  bool correct_gradient(double *L, double *B) const;
  static void stress_rate(const double (*L)[3], const double *S, double G, double hdt, bool plane,
                          double *dS);
};

}    // namespace LAMMPS_NS

#endif
#endif
