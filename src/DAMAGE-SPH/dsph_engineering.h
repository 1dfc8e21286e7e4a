// Grady-Kipp parameters from engineering data: the Weibull k, m (and the
// crack speed C_g) of a materials-file line from a tensile strength f_t
// measured at a reference strain rate and the strain-rate sensitivity
// n = d ln f_t / d ln(strain rate) of that strength.
//
// The model is the one of dsph_damage.h: damage is driven by the effective
// strain eps_eff = sigma_max / M, M = K + 4G/3, and grows as
// D^{1/3} = alpha^{1/3} r^{m/3} t^{(m+3)/3} under a constant effective
// strain rate r (threshold crossed at t0 -> 0), so the stress
// sigma = M r t (1 - D) peaks at (m+4) D = 1 with
//   sigma_peak = M r t_p (m+3)/(m+4),  t_p = ((m+4) alpha r^m)^(-1/(m+3)),
// i.e. sigma_peak = c(m) (M^m / alpha)^{1/(m+3)} r^{3/(m+3)}:
// the strength rises as the rate to the power n = 3/(m+3). Hence
//   m = 3/n - 3,
//   alpha = 1 / ((m+4) r^m t_p^{m+3}),  t_p = f_t (m+4) / (M r (m+3)),
//   k = alpha (m+1)(m+2)(m+3) / (8 pi C_g^3),
// with r the effective strain rate of the test: a uniaxial-stress test at
// strain rate eps_dot has stress rate E eps_dot, so r = E eps_dot / M.
//
// The strength of a particle at rest is its activation threshold, the
// weakest of its V k eps^m flaws: eps_min = (k V)^(-1/m), sigma_th = M
// eps_min, which falls with the particle volume V as V^(-1/m) (the Weibull
// size effect); the derivation holds where sigma_th << f_t (the threshold
// is crossed early in the loading, t0 << t_p).
//
// LAMMPS-free, header-only, C++11.

#ifndef DSPH_ENGINEERING_H
#define DSPH_ENGINEERING_H

#include "dsph_damage.h"

#include <cmath>

namespace DSPH {

struct EngineeringData {
  double E = 0, nu = 0, rho = 0;    // Young's modulus [Pa], Poisson's ratio, density [kg/m^3]
  double ft = 0;                    // tensile strength [Pa] at strain rate `rate`
  double rate = 0;                  // strain rate of the uniaxial-stress test [1/s]
  double rate_exponent = 0;         // n = d ln f_t / d ln rate, 0 < n < 1
  double cg = 0;                    // crack growth speed [m/s]; <= 0: 0.4 c_L
};

struct GradyKippMaterial {
  double rho0 = 0, K = 0, G = 0;    // the materials-file moduli
  double k = 0, m = 0, cg = 0;      // Weibull k [1/m^3], m, crack speed [m/s]
  bool valid() const { return k > 0 && m > 0 && cg > 0 && K > 0 && G > 0; }
};

inline double bulk_modulus(double E, double nu)
{
  return E / (3.0 * (1.0 - 2.0 * nu));
}
inline double shear_modulus(double E, double nu)
{
  return E / (2.0 * (1.0 + nu));
}

// m of a strength that rises as rate^n (Grady-Kipp: n = 3/(m+3))
inline double weibull_m_from_rate_exponent(double n)
{
  return 3.0 / n - 3.0;
}
inline double rate_exponent_from_weibull_m(double m)
{
  return 3.0 / (m + 3.0);
}

// peak stress under a constant effective strain rate r, threshold at t0 -> 0
inline double grady_kipp_peak_stress(double M, double alpha, double m, double r)
{
  const double tp = uniaxial_peak_time(alpha, r, m);
  return M * r * tp * (m + 3.0) / (m + 4.0);
}

// alpha that makes the peak stress at effective strain rate r equal ft
inline double grady_kipp_alpha_for_strength(double M, double ft, double m, double r)
{
  const double tp = ft * (m + 4.0) / (M * r * (m + 3.0));
  return 1.0 / ((m + 4.0) * std::pow(r, m) * std::pow(tp, m + 3.0));
}

// k from alpha (the inverse of grady_kipp_alpha)
inline double weibull_k_from_alpha(double alpha, double cg, double m)
{
  const double pi = 3.14159265358979323846;
  return alpha * (m + 1.0) * (m + 2.0) * (m + 3.0) / (8.0 * pi * cg * cg * cg);
}

// the whole derivation; an invalid result (k = 0) for data outside the
// model: E, rho, f_t, rate <= 0, nu outside (-1, 1/2), n outside (0, 1)
inline GradyKippMaterial grady_kipp_from_engineering(const EngineeringData &d)
{
  GradyKippMaterial g;
  if (!(d.E > 0 && d.rho > 0 && d.ft > 0 && d.rate > 0 && d.nu > -1.0 && d.nu < 0.5 &&
        d.rate_exponent > 0 && d.rate_exponent < 1.0))
    return g;
  g.rho0 = d.rho;
  g.K = bulk_modulus(d.E, d.nu);
  g.G = shear_modulus(d.E, d.nu);
  const double M = g.K + 4.0 * g.G / 3.0;
  g.m = weibull_m_from_rate_exponent(d.rate_exponent);
  g.cg = d.cg > 0 ? d.cg : default_crack_speed(g.K, g.G, d.rho);
  const double r = d.E * d.rate / M;    // effective strain rate of the uniaxial-stress test
  g.k = weibull_k_from_alpha(grady_kipp_alpha_for_strength(M, d.ft, g.m, r), g.cg, g.m);
  return g;
}

// activation threshold stress M (k V)^(-1/m) of a particle of volume V
inline double threshold_stress(const GradyKippMaterial &g, double volume)
{
  return (g.K + 4.0 * g.G / 3.0) * damage_threshold_strain(volume, g.k, g.m);
}

}  // namespace DSPH

#endif
