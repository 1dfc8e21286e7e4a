/* -*- c++ -*- DAMAGE-SPH: pair_style dsph/solid
   Forces of elastic-solid SPH (Gray, Monaghan & Swift 2001): the stress
   divergence of the current state with artificial viscosity and artificial
   stress, the stress of damaged particles as damage_stress says. It parses
   the materials and the discretisation (pair_style, pair_coeff) and
   publishes them as the model (dsph_model.h) in the state at each init;
   the rates (compute DSPH/RATES) and their integration (fix dsph/integrate)
   read them there. The per-particle state is found by name (dsph_state.h);
   this style never changes it, so run 0, rerun and write_dump are safe. */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dsph/solid,PairDSPHSolid);
// clang-format on
#else

#ifndef LMP_PAIR_DSPH_SOLID_H
#define LMP_PAIR_DSPH_SOLID_H

#include "pair.h"

#include "dsph_model.h"
#include "dsph_pair_loop.h"
#include "dsph_rows.h"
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

  // for fix dsph/integrate, which books the work of these forces:
  // per particle (owned), half of the artificial-viscosity dissipation rate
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

  // instantiated by the dispatch (dsph_pair_loop.h): kernel, dimension - 2,
  // list kind, then the pass's own options
  template <int SHAPE, int DIM_2, int LIST> void moment_pass();
  template <int SHAPE, int DIM_2, int LIST, int VISC, int ART, int FORM> void force_pass();
  template <int SHAPE> void shifted_reference();
  // formulation total (pair_dsph_solid_tl.cpp)
  template <int SHAPE, int DIM_2, int LIST> void tl_moment_pass();
  template <int SHAPE, int DIM_2, int LIST, int HG> void tl_force_pass();

 protected:
  // what the other styles read (published in the state at init)
  DSPH::SolidModel model;
  // settings of the forces alone
  double hfac, cut_global;
  double visc_alpha, visc_beta;
  double art_eps;
  int art_n;
  int art_mode;    // ART_STANDARD, ART_DISSIPATIVE or ART_SHIFTED (see the pair-style page)
  bigint nsingular;     // owned particles whose B was not inverted in the last force pass
  int singular_warned;  // the setup warning about such particles was printed
  std::vector<double> mat_cL;    // longitudinal sound speed per material

  class FixDSPHState *store;    // from init_style
  DSPHState::View state;

  // per-particle work arrays (owned + ghost)
  int nmax;
  DSPH::Rows<6> sig_rho2;    // damaged stress / rho^2 at the evaluation state
  DSPH::Rows<6> art;         // artificial stress tensor R (in-plane in 2D)
  DSPH::Rows<9> vmoment;     // formulation corrected: kernel moment V_j (x_j - x_i) (x) grad_i W
  DSPH::Rows<4> fvisc;       // artificial-viscosity (and dissipative artificial-stress) part of the
                        // force, and [3] the particle's share of the viscous dissipation rate
  DSPH::Rows<9> bcorr;       // formulation corrected: C = B^-T at the force positions (identity if singular)
  DSPH::Rows<9> amat;        // formulation corrected: sigma C (damaged total stress), row major 3x3
                        // formulation total: P C (PK1 stress times M^-T)
  // formulation total: reference kernel moment M, then the deformation
  // gradient F (row major 3x3); the sum G of the current relative positions;
  // reference pairs found in the neighbour list
  DSPH::Rows<9> tl_m, tl_g;
  double *tl_found;
  double hourglass;     // formulation total: hourglass coefficient alpha
  bigint tl_missing;    // owned particles with a reference pair missing from the list
  // per particle once per pass instead of per pair
  double *pmass;        // mass
  double *pvol;         // formulation corrected: m / rho
  int *art_active;      // artificial stress R != 0 (under tension)
  double *art_fref;     // artstress shifted: (W(mean spacing)/W(dx))^n of the state
  int *pmat;            // material index (map of the type), -1 for none
  double *pcL;          // longitudinal sound speed of the material
  int comm_stage;       // which fields pack_forward_comm sends
  int reverse_stage;    // which fields pack_reverse_comm sends

  template <class Shape, int DIM, int VISC, int ART, int FORM> struct ForcePass;
  template <class Shape, int DIM> struct TLMomentPass;
  template <class Shape, int DIM, int HG> struct TLForcePass;
  void tl_forces();
  double tl_cutsq() const;
  void tl_stresses();
  void tl_check_pairs();
  enum { TL_COMM_REF = 10, TL_COMM_STATE = 11, TL_REVERSE = 10 };
  int tl_pack_forward(int, int *, double *, int, int *);
  void tl_unpack_forward(int, int, double *);
  int tl_pack_reverse(int, int, double *);
  void tl_unpack_reverse(int, int *, double *);
  int parse_keyword(int narg, char **arg, int iarg, int &vgrad_given);
  bool visc_given = false, art_given = false;
  void settings_total(int vgrad_given);
  int parse_visc(int narg, char **arg, int iarg);
  int parse_artstress(int narg, char **arg, int iarg);
  void allocate();
  void grow_work(int);
  void destroy_work();
  void read_materials(const char *file, std::vector<DSPH::Material> &out);
  void forces_of_state();
  void particle_stresses(int nall);
  void correction_of_moment();
  void tally_energy();
  int list_kind() const;
  DSPH::NeighView neigh_view() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
