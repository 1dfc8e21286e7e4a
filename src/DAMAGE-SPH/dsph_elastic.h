// Elastic constitutive pieces (LAMMPS-free): linear EOS, Jaumann-rate
// Hooke's law for the deviatoric stress, stress invariants.
// Symmetric tensors are double[6] in the order xx, yy, zz, xy, xz, yz;
// L[a][b] = dv_a/dx_b.
#ifndef DSPH_ELASTIC_H
#define DSPH_ELASTIC_H

#include <cmath>

namespace DSPH {

// Component indices of a symmetric double[6] (nested so that `using namespace
// DSPH` next to LAMMPS' own enums cannot clash).
namespace Sym {
enum { XX = 0, YY = 1, ZZ = 2, XY = 3, XZ = 4, YZ = 5 };
}

inline void sym_to_matrix(const double s[6], double m[3][3])
{
  m[0][0] = s[Sym::XX];
  m[1][1] = s[Sym::YY];
  m[2][2] = s[Sym::ZZ];
  m[0][1] = m[1][0] = s[Sym::XY];
  m[0][2] = m[2][0] = s[Sym::XZ];
  m[1][2] = m[2][1] = s[Sym::YZ];
}

inline double pressure_linear(double rho, double rho0, double K) { return K * (rho / rho0 - 1.0); }

// Jaumann rate: dS = 2G(eps_dot - tr/3 I) + S Omega^T + Omega S. With
// Omega antisymmetric the rotation part is the commutator Omega S - S Omega,
// which keeps dS symmetric and traceless and makes a pure spin rotate S.
inline void deviatoric_stress_rate(const double L[3][3], const double S[6], double G, double dS[6])
{
  const double tr3 = (L[0][0] + L[1][1] + L[2][2]) / 3.0;
  double om[3][3], s[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) om[a][b] = 0.5 * (L[a][b] - L[b][a]);
  sym_to_matrix(S, s);
  // rot = Omega S - S Omega (only the 6 independent entries are needed)
  static const int ia[6] = {0, 1, 2, 0, 0, 1}, ib[6] = {0, 1, 2, 1, 2, 2};
  for (int k = 0; k < 6; ++k) {
    const int a = ia[k], b = ib[k];
    double rot = 0.0;
    for (int c = 0; c < 3; ++c) rot += om[a][c] * s[c][b] - s[a][c] * om[c][b];
    const double eps = 0.5 * (L[a][b] + L[b][a]) - (a == b ? tr3 : 0.0);
    dS[k] = 2.0 * G * eps + rot;
  }
}

// The same in plane strain (L and S without z coupling: L_xz = L_zx = L_yz
// = L_zy = L_zz = 0, S_xz = S_yz = 0): the terms that are zero there are
// left out, the others are formed as above, so the result is bit for bit
// that of deviatoric_stress_rate.
inline void deviatoric_stress_rate_plane(const double L[3][3], const double S[6], double G,
                                         double dS[6])
{
  const double tr3 = (L[0][0] + L[1][1] + 0.0) / 3.0;
  const double om01 = 0.5 * (L[0][1] - L[1][0]), om10 = 0.5 * (L[1][0] - L[0][1]);
  const double sxx = S[Sym::XX], syy = S[Sym::YY], sxy = S[Sym::XY];
  const double g2 = 2.0 * G;
  dS[Sym::XX] = g2 * (0.5 * (L[0][0] + L[0][0]) - tr3) + (om01 * sxy - sxy * om10);
  dS[Sym::YY] = g2 * (0.5 * (L[1][1] + L[1][1]) - tr3) + (om10 * sxy - sxy * om01);
  dS[Sym::ZZ] = g2 * (0.0 - tr3);
  dS[Sym::XY] = g2 * (0.5 * (L[0][1] + L[1][0])) + (om01 * syy - sxx * om01);
  dS[Sym::XZ] = 0.0;
  dS[Sym::YZ] = 0.0;
}

// The rate over a step of length 2 hdt by the midpoint rule: the rate at
// S + hdt dS(S). A forward-Euler step's rotation terms would grow |S|; plane
// (plane strain) takes the in-plane form, which gives the same numbers.
inline void deviatoric_stress_rate_midpoint(const double L[3][3], const double S[6], double G,
                                            double hdt, bool plane, double dS[6])
{
  double mid[6];
  if (plane) {
    deviatoric_stress_rate_plane(L, S, G, dS);
    for (int k = 0; k < 6; ++k) mid[k] = S[k] + hdt * dS[k];
    deviatoric_stress_rate_plane(L, mid, G, dS);
  } else {
    deviatoric_stress_rate(L, S, G, dS);
    for (int k = 0; k < 6; ++k) mid[k] = S[k] + hdt * dS[k];
    deviatoric_stress_rate(L, mid, G, dS);
  }
}

inline void total_stress(double P, const double S[6], double sigma[6])
{
  for (int k = 0; k < 6; ++k) sigma[k] = S[k];
  sigma[Sym::XX] -= P;
  sigma[Sym::YY] -= P;
  sigma[Sym::ZZ] -= P;
}

// Full tensor contraction a_ij b_ij; off-diagonals appear twice in a symmetric tensor.
inline double double_dot(const double a[6], const double b[6])
{
  return a[Sym::XX] * b[Sym::XX] + a[Sym::YY] * b[Sym::YY] + a[Sym::ZZ] * b[Sym::ZZ] +
      2.0 * (a[Sym::XY] * b[Sym::XY] + a[Sym::XZ] * b[Sym::XZ] + a[Sym::YZ] * b[Sym::YZ]);
}

// Volumetric P^2/(2K) plus shear S:S/(4G) strain energy per unit volume.
inline double elastic_energy_density(double P, const double S[6], double K, double G)
{
  return P * P / (2.0 * K) + double_dot(S, S) / (4.0 * G);
}

// Uses all six components so plane-strain sigma_zz counts.
inline double von_mises(const double sigma[6])
{
  const double m = (sigma[Sym::XX] + sigma[Sym::YY] + sigma[Sym::ZZ]) / 3.0;
  double dev[6];
  for (int k = 0; k < 6; ++k) dev[k] = sigma[k];
  dev[Sym::XX] -= m;
  dev[Sym::YY] -= m;
  dev[Sym::ZZ] -= m;
  return std::sqrt(1.5 * double_dot(dev, dev));
}

// P-wave speed: the fastest signal, which sets the stable time step.
inline double longitudinal_sound_speed(double K, double G, double rho)
{
  return std::sqrt((K + 4.0 * G / 3.0) / rho);
}

}    // namespace DSPH

#endif
