// Westergaard's reservoir on a vertical dam face, and the hydrostatic
// pressure of the same water: the closed forms fix dsph/reservoir lumps
// onto the face particles.
//
// Westergaard (1933), rigid dam, incompressible water, vertical upstream
// face, reservoir of depth H: the hydrodynamic pressure on the face when the
// face accelerates towards the water with a (absolute, normal to the face) is
// very nearly the parabola
//
//   p(z) = (7/8) rho_w a sqrt(H (H - z)),   0 <= z <= H,
//
// z the height above the reservoir bottom: the face carries an added mass
// per unit area m_a(z) = (7/8) rho_w sqrt(H (H - z)). Per unit width of face
//
//   int_0^H m_a dz     = (7/12) rho_w H^2       (total force (7/12) rho_w a H^2)
//   int_0^H m_a z dz   = (7/30) rho_w H^3       (resultant at 0.4 H)
//
// and the hydrostatic pressure rho_w g (H - z) gives rho_w g H^2 / 2 at H/3.
//
// Lumping onto particles: a face particle at height zc owns the strip
// [zc - s/2, zc + s/2] of the face (s: particle spacing). "strip" lumping
// integrates m_a and the hydrostatic pressure exactly over the strip,
// clipped to the water column [0, H]: strips that tile [0, H] give the
// totals to round-off, whatever s. "point" lumping takes the value at zc
// times s (midpoint rule): its total converges as s^1.5 because of the
// square-root edge at the surface (see point_sum_error()).
#ifndef DSPH_WESTERGAARD_H
#define DSPH_WESTERGAARD_H

#include <algorithm>
#include <cmath>

namespace DSPH {
namespace Westergaard {

  constexpr double coefficient = 7.0 / 8.0;

  // added mass per unit area of face [kg/m^2] at height z above the bottom
  inline double added_mass_per_area(double rho_w, double H, double z)
  {
    if (!(z >= 0.0) || !(z <= H)) return 0.0;
    return coefficient * rho_w * std::sqrt(H * (H - z));
  }

  // hydrodynamic pressure [Pa] for a face normal acceleration a towards the water
  inline double pressure(double rho_w, double H, double a, double z)
  {
    return added_mass_per_area(rho_w, H, z) * a;
  }

  // hydrostatic pressure [Pa]
  inline double hydrostatic_pressure(double rho_w, double g, double H, double z)
  {
    if (!(z >= 0.0) || !(z <= H)) return 0.0;
    return rho_w * g * (H - z);
  }

  // totals per unit width of face
  inline double total_added_mass(double rho_w, double H) { return 7.0 / 12.0 * rho_w * H * H; }
  inline double total_force(double rho_w, double H, double a) { return total_added_mass(rho_w, H) * a; }
  inline double added_mass_moment(double rho_w, double H) { return 7.0 / 30.0 * rho_w * H * H * H; }
  inline double hydrostatic_force(double rho_w, double g, double H) { return 0.5 * rho_w * g * H * H; }
  inline double hydrostatic_moment(double rho_w, double g, double H)
  {
    return rho_w * g * H * H * H / 6.0;
  }

  // int_{z0}^{z1} m_a dz per unit width, the interval clipped to [0, H]
  inline double added_mass_integral(double rho_w, double H, double z0, double z1)
  {
    const double a = std::max(0.0, std::min(z0, H)), b = std::max(0.0, std::min(z1, H));
    if (!(b > a)) return 0.0;
    const double da = H - a, db = H - b;
    // (7/8) rho_w sqrt(H) (2/3) [(H - a)^1.5 - (H - b)^1.5]
    return coefficient * rho_w * std::sqrt(H) * (2.0 / 3.0) * (da * std::sqrt(da) - db * std::sqrt(db));
  }

  // int_{z0}^{z1} rho_w g (H - z) dz per unit width, clipped to [0, H]
  inline double hydrostatic_integral(double rho_w, double g, double H, double z0, double z1)
  {
    const double a = std::max(0.0, std::min(z0, H)), b = std::max(0.0, std::min(z1, H));
    if (!(b > a)) return 0.0;
    const double da = H - a, db = H - b;
    return 0.5 * rho_w * g * (da * da - db * db);
  }

  enum class Lumping { Strip, Point };

  // added mass [kg] of a face particle at height zc, strip height s, strip
  // width w (1 m in 2D, s in 3D)
  inline double particle_added_mass(double rho_w, double H, double zc, double s, double w,
                                    Lumping lump)
  {
    if (lump == Lumping::Point) return added_mass_per_area(rho_w, H, zc) * s * w;
    return added_mass_integral(rho_w, H, zc - 0.5 * s, zc + 0.5 * s) * w;
  }

  // hydrostatic force [N] on a face particle (magnitude, pushing the face
  // away from the water)
  inline double particle_hydrostatic_force(double rho_w, double g, double H, double zc, double s,
                                           double w, Lumping lump)
  {
    if (lump == Lumping::Point) return hydrostatic_pressure(rho_w, g, H, zc) * s * w;
    return hydrostatic_integral(rho_w, g, H, zc - 0.5 * s, zc + 0.5 * s) * w;
  }

  // length of the strip [zc - s/2, zc + s/2] under water
  inline double wetted_length(double H, double zc, double s)
  {
    const double a = std::max(0.0, std::min(zc - 0.5 * s, H));
    const double b = std::max(0.0, std::min(zc + 0.5 * s, H));
    return b - a;
  }

  // Point lumping of N = H/s strips at the strip centres (k + 1/2) s: the
  // relative error of the total added mass, sum/((7/12) rho_w H^2) - 1, is
  //   c N^(-3/2) - N^(-2)/32 + ...,  c = (3/2) zeta(-1/2, 1/2)
  //                                    = (3/2) (2^(-1/2) - 1) zeta(-1/2) = 0.0913...
  // (generalised Euler-Maclaurin: the first term from the sqrt(H - z) edge
  // at the surface, the second the ordinary midpoint term -s^2 f'/24 of the
  // regular end at the bottom); the midpoint sum is too large: 0.69 % at
  // N = 5, 0.26 % at N = 10.
  inline double point_sum_error(int N)
  {
    const double zeta_m_half = -0.207886224977354566;    // Riemann zeta(-1/2)
    const double c = 1.5 * (std::sqrt(0.5) - 1.0) * zeta_m_half;
    const double n = static_cast<double>(N);
    return c * std::pow(n, -1.5) - 1.0 / (32.0 * n * n);
  }

}    // namespace Westergaard
}    // namespace DSPH

#endif
