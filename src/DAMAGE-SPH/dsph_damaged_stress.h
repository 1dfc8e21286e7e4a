// The stress a damaged particle carries, its elastic energy, and what a
// damage increment and friction release. LAMMPS-free; symmetric tensors are
// double[6] (xx, yy, zz, xy, xz, yz).
//
// Two models (pair_style dsph/solid keyword damage_stress):
//
// principal (Das & Cleary's form): the undamaged total stress with its
//   tensile principal values scaled by (1 - D). The stored deviator S stays
//   the undamaged one, so shear of a broken particle builds a compressive
//   principal stress that nothing limits. Energy: psi of the acting stress
//   with the undamaged compliance (dsph_fracture_energy.h).
//
// degrade (a two-phase mixture after Benz & Asphaug 1995 and Collins,
//   Melosh & Ivanov 2004): a volume fraction 1 - D is intact, with the
//   undamaged pressure P and deviator S; the fraction D is rubble, which
//   carries pressure only in compression (max(P, 0), P from the actual
//   density) and a deviator S_r of its own, held inside the friction cone
//   sqrt(J2(S_r)) <= mu max(P, 0) (Drucker-Prager without cohesion; mu = 0 is
//   cohesionless, frictionless rubble). Acting stress
//     P_d = (1 - D) P + D max(P, 0),   S_d = (1 - D) S + D S_r.
//   Energy, the potential of that stress at fixed D:
//     psi_d = (1 - D) [P^2/(2K) + S:S/(4G)] + D [max(P,0)^2/(2K) + S_r:S_r/(4G)].
//   A damage increment moves material from the intact to the rubble phase;
//   it brings its deviator projected onto the cone, and S_r becomes the
//   volume-weighted mean. The energy this releases, psi_d(old) - psi_d(new),
//   is >= 0: the tensile volumetric energy and the part of S outside the
//   cone are lost, and mixing two deviators never raises the mean of their
//   quadratic energy (Jensen). The cone's return mapping releases
//   S_r:S_r/(4G) (trial) - S_r:S_r/(4G) (returned) >= 0: friction.
//   A fully damaged particle stores S = S_r: its stored state is bounded
//   by the cone.
#ifndef DSPH_DAMAGED_STRESS_H
#define DSPH_DAMAGED_STRESS_H

#include "dsph_elastic.h"
#include "dsph_fracture_energy.h"
#include "dsph_principal.h"

#include <cmath>

namespace DSPH {

enum class DamagedStress { Principal, Degrade };

// The largest deviator the rubble holds: the Frobenius norm |S_r| with
// sqrt(J2) = |S_r|/sqrt(2) <= mu max(P, 0).
inline double friction_limit_norm(double P, double mu)
{
  return (P > 0.0 && mu > 0.0) ? std::sqrt(2.0) * mu * P : 0.0;
}

// S scaled back onto the friction cone (radial return); out may alias S.
inline void friction_project(const double S[6], double P, double mu, double out[6])
{
  const double lim = friction_limit_norm(P, mu);
  const double n2 = double_dot(S, S);
  const double f = (n2 > lim * lim) ? (lim > 0.0 ? lim / std::sqrt(n2) : 0.0) : 1.0;
  for (int k = 0; k < 6; ++k) out[k] = f * S[k];
}

// Return mapping of the rubble deviator after its elastic trial step from
// S_old; gives the energy per unit rubble volume the friction dissipated.
// The scheme's work on the step is that of the mean of the stresses the
// forces use before and after it, (S_old + S_new)/2 : (S_trial - S_old)/(2G)
// (the staggered update telescopes with it), so the dissipation is that
// work less the change of S:S/(4G), which for the radial return
// S_new = f S_trial is (1 - f) (S_old + S_new) : S_trial / (4G). Booking
// S_trial:S_trial - S_new:S_new instead would count, in every sliding step,
// the trial's (2G de)^2/(4G), which no force ever worked in: an error of
// order dt per unit time. A step whose stress reverses can make the
// expression negative; friction never returns energy, so it is clipped at 0.
inline double friction_return(double Sr[6], const double S_old[6], double P, double mu, double G)
{
  double ret[6];
  friction_project(Sr, P, mu, ret);
  const double n2 = double_dot(Sr, Sr);
  if (!(n2 > 0.0)) return 0.0;
  const double f = std::sqrt(double_dot(ret, ret) / n2);
  double mean[6];
  for (int k = 0; k < 6; ++k) mean[k] = S_old[k] + ret[k];
  const double w = (1.0 - f) * double_dot(mean, Sr) / (4.0 * G);
  for (int k = 0; k < 6; ++k) Sr[k] = ret[k];
  return w > 0.0 ? w : 0.0;
}

// Acting total stress of the degrade model.
inline void degrade_stress(double P, const double S[6], const double Sr[6], double D,
                           double sigma[6])
{
  const double d = D < 1.0 ? (D > 0.0 ? D : 0.0) : 1.0;
  const double Pd = (1.0 - d) * P + d * (P > 0.0 ? P : 0.0);
  for (int k = 0; k < 6; ++k) sigma[k] = (1.0 - d) * S[k] + d * Sr[k];
  sigma[Sym::XX] -= Pd;
  sigma[Sym::YY] -= Pd;
  sigma[Sym::ZZ] -= Pd;
}

inline double degrade_energy_density(double P, const double S[6], const double Sr[6], double D,
                                     double K, double G)
{
  const double d = D < 1.0 ? (D > 0.0 ? D : 0.0) : 1.0;
  const double Pc = P > 0.0 ? P : 0.0;
  return (1.0 - d) * (P * P / (2.0 * K) + double_dot(S, S) / (4.0 * G)) +
      d * (Pc * Pc / (2.0 * K) + double_dot(Sr, Sr) / (4.0 * G));
}

// Damage grows from D_old to D_new at the fixed state (P, S): the new rubble
// brings S projected onto the cone, S_r becomes the mean of old and new
// rubble. Returns the energy density released (>= 0 up to round-off).
inline double degrade_transfer(double P, const double S[6], double Sr[6], double D_old,
                               double D_new, double mu, double K, double G)
{
  if (!(D_new > D_old)) return 0.0;
  const double before = degrade_energy_density(P, S, Sr, D_old, K, G);
  double proj[6];
  friction_project(S, P, mu, proj);
  const double dold = D_old > 0.0 ? D_old : 0.0, dnew = D_new < 1.0 ? D_new : 1.0;
  for (int k = 0; k < 6; ++k) Sr[k] = (dold * Sr[k] + (dnew - dold) * proj[k]) / dnew;
  return before - degrade_energy_density(P, S, Sr, dnew, K, G);
}

// The stress that acts, for either model (Sr is ignored by principal).
inline void acting_stress(DamagedStress model, double P, const double S[6], const double Sr[6],
                          double D, double sigma[6])
{
  if (model == DamagedStress::Degrade && D > 0.0) {
    degrade_stress(P, S, Sr, D, sigma);
    return;
  }
  total_stress(P, S, sigma);
  if (D > 0.0) scale_tensile_principal(sigma, 1.0 - (D < 1.0 ? D : 1.0), sigma);
}

inline double acting_energy_density(DamagedStress model, double P, const double S[6],
                                    const double Sr[6], double D, double K, double G)
{
  if (model == DamagedStress::Degrade && D > 0.0)
    return degrade_energy_density(P, S, Sr, D, K, G);
  return damaged_energy_density(P, S, D, K, G);
}

}    // namespace DSPH

#endif
