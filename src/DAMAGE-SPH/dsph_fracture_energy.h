// Elastic energy of the stress that acts in a damaged particle, and the
// energy that a damage increment releases (fracture dissipation).
// LAMMPS-free; symmetric tensors are double[6] (xx, yy, zz, xy, xz, yz).
//
// The acting stress is the undamaged stress with its tensile principal
// values scaled by (1 - D). Its energy uses the undamaged compliance:
//   psi(sigma_d) = P_d^2/(2K) + S_d:S_d/(4G),  P_d = -tr(sigma_d)/3.
// Raising D at fixed undamaged stress never raises psi when nu >= 0
// (3K >= 2G): in the principal frame psi is a quadratic form whose
// off-diagonal entries are <= 0, and only positive entries shrink. So the
// release psi(D_old) - psi(D_new) booked per increment is >= 0 and the
// accumulated fracture dissipation cannot decrease.
#ifndef DSPH_FRACTURE_ENERGY_H
#define DSPH_FRACTURE_ENERGY_H

#include "dsph_elastic.h"
#include "dsph_principal.h"

namespace DSPH {

// Energy per unit volume of a total stress tensor with compliance (K, G).
inline double stress_energy_density(const double sigma[6], double K, double G)
{
  const double P = -(sigma[Sym::XX] + sigma[Sym::YY] + sigma[Sym::ZZ]) / 3.0;
  double S[6];
  for (int k = 0; k < 6; ++k) S[k] = sigma[k];
  S[Sym::XX] += P;
  S[Sym::YY] += P;
  S[Sym::ZZ] += P;
  double w = P * P / (2.0 * K);
  if (G > 0.0) w += double_dot(S, S) / (4.0 * G);
  return w;
}

// Energy density of the acting (damaged) stress of the state (P, S, D).
inline double damaged_energy_density(double P, const double S[6], double D, double K, double G)
{
  if (!(D > 0.0)) return elastic_energy_density(P, S, K, G);
  double sig[6];
  total_stress(P, S, sig);
  scale_tensile_principal(sig, 1.0 - (D < 1.0 ? D : 1.0), sig);
  return stress_energy_density(sig, K, G);
}

// Energy density released when D grows from D_old to D_new at the fixed
// undamaged state (P, S).
inline double fracture_release_density(double P, const double S[6], double D_old, double D_new,
                                       double K, double G)
{
  if (!(D_new > D_old)) return 0.0;
  return damaged_energy_density(P, S, D_old, K, G) - damaged_energy_density(P, S, D_new, K, G);
}

}    // namespace DSPH

#endif
