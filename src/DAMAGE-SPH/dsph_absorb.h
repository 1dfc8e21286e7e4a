/* -*- c++ -*- DAMAGE-SPH: the absorbing (viscous) boundary of Lysmer and
   Kuhlemeyer (1969), "Finite dynamic model for infinite media", J. Eng.
   Mech. Div. ASCE 95(EM4), 859-877.  Knows nothing of LAMMPS.

   Dashpots on the boundary of an elastic body with outward unit normal n
   exert the traction
       t = -a rho c_p (v_rel . n) n - b rho c_s (v_rel - (v_rel . n) n),
   v_rel = v - v_ref, c_p = sqrt((K + 4G/3)/rho0), c_s = sqrt(G/rho0); with
   a = b = 1 (the fix's choice) a plane P or S wave that meets the boundary
   at normal incidence leaves the body without reflection.

   lk_reflection_p() and lk_reflection_sv() solve the plane-strain problem
   of a plane P or SV wave meeting such a boundary at an angle: the
   reflected P and SV amplitudes, and the energy fractions that are
   reflected as P, as SV and absorbed by the dashpots (time averages of a
   harmonic wave; they do not depend on the frequency).  a = b = 0 is the
   free surface, a, b -> infinity the rigid one. */

#ifndef DSPH_ABSORB_H
#define DSPH_ABSORB_H

#include <cmath>
#include <complex>

namespace DSPH {

// t = -rho (a c_p (v.n) n + b c_s (v - (v.n) n)); n must be a unit vector
inline void lk_traction(const double n[3], const double vrel[3], double rho, double cp,
                        double cs, double t[3], double a = 1.0, double b = 1.0)
{
  const double vn = vrel[0] * n[0] + vrel[1] * n[1] + vrel[2] * n[2];
  for (int k = 0; k < 3; ++k) {
    const double vnk = vn * n[k];
    t[k] = -rho * (a * cp * vnk + b * cs * (vrel[k] - vnk));
  }
}

// Reflection of a plane wave at the viscous boundary x = 0 of the body
// x < 0 (outward normal +x), plane strain.  Angles from the normal, in
// radians.  Displacement of each wave: B p exp(i k (d . x) - i w t) with d
// the propagation direction and p the polarisation: p = d for P, p = d
// turned by +90 degrees, (-d_y, d_x), for SV.  PP, PS (or SP, SS) are the
// reflected amplitudes B for an incident B = 1.  An evanescent reflected P
// (SV incidence beyond the critical angle asin(c_s/c_p)) has complex
// cos(angle) and carries no energy: its energy fraction is 0 and
// `evanescent` is set.
struct LKReflection {
  std::complex<double> same, other;    // reflected amplitude of the incident kind, of the other kind
  double angle_other;                  // angle of the reflected wave of the other kind (NaN if evanescent)
  bool evanescent;
  double energy_same, energy_other;    // energy fractions reflected as the incident kind and the other
  double energy_absorbed;              // fraction dissipated by the dashpots (the three sum to 1)
  double energy_reflected() const { return energy_same + energy_other; }
};

namespace detail {

  using cplx = std::complex<double>;

  // the two boundary conditions sigma_xx + a rho c_p v_x = 0 and
  // sigma_xy + b rho c_s v_y = 0 for one wave, divided by i w B exp(...)
  struct BoundaryRow {
    cplx g[2];
    cplx p[2];    // polarisation (for the boundary velocity)
  };

  inline BoundaryRow boundary_row(cplx dx, cplx dy, bool pwave, double c, double rho,
                                  double lambda, double G, double cp, double cs, double a,
                                  double b)
  {
    BoundaryRow r;
    cplx px, py;
    if (pwave) {
      px = dx;
      py = dy;
    } else {
      px = -dy;
      py = dx;
    }
    const cplx dp = dx * px + dy * py;
    r.g[0] = (lambda * dp + 2.0 * G * dx * px) / c - a * rho * cp * px;
    r.g[1] = G * (dx * py + dy * px) / c - b * rho * cs * py;
    r.p[0] = px;
    r.p[1] = py;
    return r;
  }

  // incident wave of speed ci at angle ti (toward +x), the reflected wave of
  // the same kind at ti, the other kind with speed co
  inline LKReflection solve(bool incident_p, double ti, double rho, double K, double G,
                            double a, double b)
  {
    const double cp = std::sqrt((K + 4.0 * G / 3.0) / rho), cs = std::sqrt(G / rho);
    const double lambda = K - 2.0 * G / 3.0;
    const double ci = incident_p ? cp : cs, co = incident_p ? cs : cp;
    const double si = std::sin(ti), ci_cos = std::cos(ti);
    // Snell: sin(to)/co = sin(ti)/ci
    const double so = si * co / ci;
    cplx co_cos;
    LKReflection out;
    if (so <= 1.0) {
      co_cos = std::sqrt(1.0 - so * so);
      out.angle_other = std::asin(so);
      out.evanescent = false;
    } else {
      // decays into the body (x -> -infinity): exp(i k (-cos) x) with
      // cos = +i sqrt(sin^2 - 1)
      co_cos = cplx(0.0, std::sqrt(so * so - 1.0));
      out.angle_other = std::nan("");
      out.evanescent = true;
    }
    const BoundaryRow inc =
        boundary_row(ci_cos, si, incident_p, ci, rho, lambda, G, cp, cs, a, b);
    const BoundaryRow same =
        boundary_row(-ci_cos, si, incident_p, ci, rho, lambda, G, cp, cs, a, b);
    const BoundaryRow other =
        boundary_row(-co_cos, so, !incident_p, co, rho, lambda, G, cp, cs, a, b);
    // R_same g_same + R_other g_other = -g_inc (Cramer)
    const cplx det = same.g[0] * other.g[1] - same.g[1] * other.g[0];
    out.same = (-inc.g[0] * other.g[1] + inc.g[1] * other.g[0]) / det;
    out.other = (-same.g[0] * inc.g[1] + same.g[1] * inc.g[0]) / det;
    // energy flux normal to the boundary of a propagating wave: 1/2 rho w^2 |B|^2 c cos
    const double flux_in = ci * ci_cos;
    out.energy_same = std::norm(out.same);
    out.energy_other = out.evanescent ? 0.0 : std::norm(out.other) * co * co_cos.real() / flux_in;
    // dashpot power 1/2 rho w^2 (a c_p |V_x|^2 + b c_s |V_y|^2), V = sum of B p at x = 0
    const cplx vx = inc.p[0] + out.same * same.p[0] + out.other * other.p[0];
    const cplx vy = inc.p[1] + out.same * same.p[1] + out.other * other.p[1];
    out.energy_absorbed = (a * cp * std::norm(vx) + b * cs * std::norm(vy)) / flux_in;
    return out;
  }

}    // namespace detail

// P wave at angle theta: same = PP, other = PS
inline LKReflection lk_reflection_p(double theta, double rho, double K, double G, double a = 1.0,
                                    double b = 1.0)
{
  return detail::solve(true, theta, rho, K, G, a, b);
}

// SV wave at angle phi: same = SS, other = SP
inline LKReflection lk_reflection_sv(double phi, double rho, double K, double G, double a = 1.0,
                                     double b = 1.0)
{
  return detail::solve(false, phi, rho, K, G, a, b);
}

}    // namespace DSPH

#endif
