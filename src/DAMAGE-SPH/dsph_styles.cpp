// DAMAGE-SPH style table: one line per style.

#include "dsph_styles.h"

#include "compute_dsph_energy.h"
#include "compute_dsph_fragments.h"
#include "compute_dsph_rates.h"
#include "compute_dsph_stress_atom.h"
#include "fix_dsph_absorb.h"
#include "fix_dsph_ground.h"
#include "fix_dsph_integrate.h"
#include "fix_dsph_reservoir.h"
#include "fix_dsph_spectrum.h"
#include "fix_dsph_state.h"
#include "pair_dsph_solid.h"

#include "force.h"
#include "modify.h"

using namespace LAMMPS_NS;

namespace {
template <class T> Pair *make_pair(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> Fix *make_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Compute *make_compute(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
}    // namespace

namespace LAMMPS_NS {
namespace DSPHStyles {

  const PairStyleEntry pair_styles[npair_styles] = {
      {"dsph/solid", "elastic-solid SPH with Grady-Kipp damage", &make_pair<PairDSPHSolid>},
  };
  const FixStyleEntry fix_styles[nfix_styles] = {
      {"dsph/integrate", "time integration of the per-particle state of dsph/solid",
       &make_fix<FixDSPHIntegrate>},
      {"dsph/ground", "prescribed ground motion (sine, accelerogram) of a group",
       &make_fix<FixDSPHGround>},
      {"dsph/spectrum", "power spectral density of global quantities (FFTW)",
       &make_fix<FixDSPHSpectrum>},
      {"DSPH/STATE", "internal: per-particle state of dsph/solid (made by dsph/integrate)",
       &make_fix<FixDSPHState>},
      {"dsph/absorb", "Lysmer-Kuhlemeyer absorbing (viscous) boundary of a group",
       &make_fix<FixDSPHAbsorb>},
      {"dsph/reservoir", "reservoir on a vertical face: Westergaard added mass, hydrostatic pressure",
       &make_fix<FixDSPHReservoir>},
  };
  const ComputeStyleEntry compute_styles[ncompute_styles] = {
      {"dsph/energy", "kinetic, elastic, gravitational, dissipated energy, damage fraction",
       &make_compute<ComputeDSPHEnergy>},
      {"dsph/stress/atom", "per-particle pressure, von Mises, principal and component stress",
       &make_compute<ComputeDSPHStressAtom>},
      {"DSPH/RATES", "internal: rate pass of dsph/solid (made by dsph/integrate)",
       &make_compute<ComputeDSPHRates>},
      {"dsph/fragments", "connected fragments of damaged particles: count, largest mass, ID per atom",
       &make_compute<ComputeDSPHFragments>},
  };

  void register_styles(LAMMPS *lmp)
  {
    for (int i = 0; i < npair_styles; ++i)
      (*lmp->force->pair_map)[pair_styles[i].name] = pair_styles[i].create;
    for (int i = 0; i < nfix_styles; ++i)
      (*lmp->modify->fix_map)[fix_styles[i].name] = fix_styles[i].create;
    for (int i = 0; i < ncompute_styles; ++i)
      (*lmp->modify->compute_map)[compute_styles[i].name] = compute_styles[i].create;
  }

  void print_style_list(FILE *fp)
  {
    fprintf(fp, "\n* DAMAGE-SPH styles (registered by this executable):\n\n");
    for (int i = 0; i < npair_styles; ++i)
      fprintf(fp, "pair_style    %-18s %s\n", pair_styles[i].name, pair_styles[i].info);
    for (int i = 0; i < nfix_styles; ++i)
      fprintf(fp, "fix           %-18s %s\n", fix_styles[i].name, fix_styles[i].info);
    for (int i = 0; i < ncompute_styles; ++i)
      fprintf(fp, "compute       %-18s %s\n", compute_styles[i].name, compute_styles[i].info);
    fprintf(fp, "\n");
  }

}    // namespace DSPHStyles
}    // namespace LAMMPS_NS
