#include "dsph_principal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

using namespace DSPH;

namespace {

double urand() { return 2.0 * std::rand() / RAND_MAX - 1.0; }

double frob(const double s[6]) { return std::sqrt(double_dot(s, s)); }

// Random rotation from a random unit quaternion.
void random_rotation(double R[3][3])
{
  double q[4], n = 0.0;
  for (double &x : q) {
    x = urand();
    n += x * x;
  }
  n = std::sqrt(n);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  R[0][0] = 1 - 2 * (y * y + z * z);
  R[0][1] = 2 * (x * y - w * z);
  R[0][2] = 2 * (x * z + w * y);
  R[1][0] = 2 * (x * y + w * z);
  R[1][1] = 1 - 2 * (x * x + z * z);
  R[1][2] = 2 * (y * z - w * x);
  R[2][0] = 2 * (x * z - w * y);
  R[2][1] = 2 * (y * z + w * x);
  R[2][2] = 1 - 2 * (x * x + y * y);
}

// s = R diag(l) R^T
void compose(const double R[3][3], const double l[3], double s[6])
{
  double m[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      m[a][b] = 0.0;
      for (int k = 0; k < 3; ++k) m[a][b] += R[a][k] * l[k] * R[b][k];
    }
  s[0] = m[0][0];
  s[1] = m[1][1];
  s[2] = m[2][2];
  s[3] = m[0][1];
  s[4] = m[0][2];
  s[5] = m[1][2];
}

// sum_k eval_k evec_k evec_k^T must give back s; evec orthonormal; eval sorted.
void check_round_trip(const double s[6], void (*solver)(const double *, double *, double (*)[3]),
                      double rtol = 1e-12)
{
  double eval[3], evec[3][3];
  solver(s, eval, evec);
  EXPECT_GE(eval[0], eval[1]);
  EXPECT_GE(eval[1], eval[2]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double d = 0.0;
      for (int k = 0; k < 3; ++k) d += evec[i][k] * evec[j][k];
      EXPECT_NEAR(d, i == j ? 1.0 : 0.0, 1e-13);
    }
  double back[3][3], m[3][3];
  sym_to_matrix(s, m);
  const double scale = frob(s) > 0 ? frob(s) : 1.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      back[a][b] = 0.0;
      for (int k = 0; k < 3; ++k) back[a][b] += eval[k] * evec[k][a] * evec[k][b];
      EXPECT_NEAR(back[a][b], m[a][b], rtol * scale) << a << b;
    }
}

void general(const double *s, double *e, double (*v)[3]) { principal_stress(s, e, v); }
void jacobi(const double *s, double *e, double (*v)[3]) { principal_stress_jacobi(s, e, v); }
void plane(const double *s, double *e, double (*v)[3]) { principal_stress_plane(s, e, v); }

}    // namespace

TEST(Principal, RoundTripRandom)
{
  std::srand(11);
  for (int t = 0; t < 2000; ++t) {
    double s[6];
    const double mag = std::pow(10.0, 6.0 * urand());    // 1e-6 .. 1e6
    for (double &x : s) x = mag * urand();
    check_round_trip(s, general);
    check_round_trip(s, jacobi);
  }
}

TEST(Principal, KnownSpectrumRotated)
{
  std::srand(5);
  const double spectra[][3] = {{3, 1, -2},     {5, 5, -1},    {2, -4, -4}, {7, 7, 7},
                               {1, 1e-9, 0},   {1, 0, 0},     {0, 0, 0},   {1e8, -1e8, 1},
                               {1, 1 + 1e-12, -1}};
  for (const auto &l : spectra) {
    for (int t = 0; t < 50; ++t) {
      double R[3][3], s[6];
      random_rotation(R);
      compose(R, l, s);
      check_round_trip(s, general);
      double eval[3], evec[3][3];
      principal_stress(s, eval, evec);
      std::vector<double> ls(l, l + 3);
      std::sort(ls.begin(), ls.end(), [](double a, double b) { return a > b; });
      const double scale = std::fabs(ls[0]) + std::fabs(ls[2]) + 1e-300;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(eval[k], ls[k], 1e-13 * scale);
      EXPECT_NEAR(max_principal(s), ls[0], 1e-13 * scale);
    }
  }
}

TEST(Principal, DegenerateAndDiagonal)
{
  const double cases[][6] = {
      {0, 0, 0, 0, 0, 0},   {2, 2, 2, 0, 0, 0},  {-3, -3, -3, 0, 0, 0}, {1, 2, 3, 0, 0, 0},
      {0, 0, 5, 0, 0, 0},   {1, 1, 0, 0, 0, 0},  {0, 0, 0, 1, 0, 0},    {0, 0, 0, 0, 1, 0},
      {0, 0, 0, 0, 0, 1},   {0, 0, 0, 1, 1, 1},  {1, 1, 1, 1, 1, 1},    {4, 4, 1, 0, 1e-300, 0},
      {1, 1, 1, 0, 1e-20, 0}, {2, 2, 2, 1e-17, 0, 0}};
  for (const auto &s : cases) {
    check_round_trip(s, general);
    check_round_trip(s, jacobi);
  }
  // isotropic: all eigenvalues equal the pressure
  double eval[3], evec[3][3];
  const double iso[6] = {-3, -3, -3, 0, 0, 0};
  principal_stress(iso, eval, evec);
  for (double e : eval) EXPECT_EQ(e, -3.0);
  // all-ones matrix: eigenvalues 3, 0, 0
  const double ones[6] = {1, 1, 1, 1, 1, 1};
  principal_stress(ones, eval, evec);
  EXPECT_NEAR(eval[0], 3.0, 1e-14);
  EXPECT_NEAR(eval[1], 0.0, 1e-14);
  EXPECT_NEAR(eval[2], 0.0, 1e-14);
  EXPECT_NEAR(std::fabs(evec[0][0] + evec[0][1] + evec[0][2]), std::sqrt(3.0), 1e-14);
}

TEST(Principal, PlaneStrainFastPathMatchesJacobi)
{
  std::srand(9);
  for (int t = 0; t < 1000; ++t) {
    const double s[6] = {urand(), urand(), urand(), urand(), 0.0, 0.0};
    check_round_trip(s, plane);
    double e1[3], v1[3][3], e2[3], v2[3][3];
    principal_stress(s, e1, v1);    // dispatches to the fast path
    principal_stress_jacobi(s, e2, v2);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e1[k], e2[k], 1e-14);
    for (int k = 0; k < 3; ++k) {
      // eigenvectors agree up to sign where the eigenvalue is simple
      const double gap = std::fmin(k > 0 ? e1[k - 1] - e1[k] : 1e300, k < 2 ? e1[k] - e1[k + 1] : 1e300);
      if (gap < 1e-6) continue;
      double d = 0.0;
      for (int c = 0; c < 3; ++c) d += v1[k][c] * v2[k][c];
      EXPECT_NEAR(std::fabs(d), 1.0, 1e-12);
    }
    EXPECT_EQ(max_principal(s), e1[0]);
  }
  // known in-plane case: [[1, 2], [2, 1]] -> 3 and -1, zz = 0.5
  const double s[6] = {1, 1, 0.5, 2, 0, 0};
  double e[3], v[3][3];
  principal_stress(s, e, v);
  EXPECT_NEAR(e[0], 3.0, 1e-15);
  EXPECT_NEAR(e[1], 0.5, 1e-15);
  EXPECT_NEAR(e[2], -1.0, 1e-15);
  EXPECT_NEAR(std::fabs(v[0][0]), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(v[0][0] * v[0][1], 0.5, 1e-15);    // along (1, 1)/sqrt(2)
  EXPECT_EQ(v[1][2] * v[1][2], 1.0);
}

TEST(Principal, ScaleTensileIdentityAtFactorOne)
{
  std::srand(13);
  for (int t = 0; t < 200; ++t) {
    double s[6], out[6];
    for (double &x : s) x = urand();
    scale_tensile_principal(s, 1.0, out);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(out[k], s[k]);
  }
}

TEST(Principal, ScaleTensileRemovesPositiveEigenvalues)
{
  std::srand(17);
  for (int t = 0; t < 500; ++t) {
    double R[3][3], l[3], s[6], out[6];
    random_rotation(R);
    for (double &x : l) x = urand();
    compose(R, l, s);
    for (double factor : {0.0, 0.25}) {
      scale_tensile_principal(s, factor, out);
      double expect_l[3], expect[6];
      for (int k = 0; k < 3; ++k) expect_l[k] = l[k] > 0 ? factor * l[k] : l[k];
      compose(R, expect_l, expect);
      for (int k = 0; k < 6; ++k) EXPECT_NEAR(out[k], expect[k], 1e-13);
    }
    scale_tensile_principal(s, 0.0, out);
    EXPECT_LE(max_principal(out), 1e-14);
  }
}

TEST(Principal, ScaleTensilePlaneStrainAndCompressive)
{
  // all-compressive: unchanged bit for bit (general and plane-strain path)
  const double comp[6] = {-3, -2, -1, 0.5, 0.2, -0.1};
  const double comp2[6] = {-3, -2, -1, 0.5, 0.0, 0.0};
  double out[6];
  for (const double *s : {comp, comp2}) {
    scale_tensile_principal(s, 0.0, out);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(out[k], s[k]);
  }
  // plane strain: in-plane [[1, 2], [2, 1]] has +3 along (1,1)/sqrt2 and -1; zz = +0.5
  const double s[6] = {1, 1, 0.5, 2, 0, 0};
  scale_tensile_principal(s, 0.0, out);
  // remaining: -1 along (1,-1)/sqrt2 -> xx = yy = -0.5, xy = +0.5; zz removed
  EXPECT_NEAR(out[0], -0.5, 1e-15);
  EXPECT_NEAR(out[1], -0.5, 1e-15);
  EXPECT_NEAR(out[2], 0.0, 1e-15);
  EXPECT_NEAR(out[3], 0.5, 1e-15);
  EXPECT_EQ(out[4], 0.0);
  EXPECT_EQ(out[5], 0.0);
  // half damage
  scale_tensile_principal(s, 0.5, out);
  EXPECT_NEAR(out[0], 0.25, 1e-15);    // (1.5 - 1)/2
  EXPECT_NEAR(out[3], 1.25, 1e-15);    // (1.5 + 1)/2
  EXPECT_NEAR(out[2], 0.25, 1e-15);
}

TEST(Principal, MaxPrincipal)
{
  const double uni[6] = {-2, 5, 1, 0, 0, 0};
  EXPECT_EQ(max_principal(uni), 5.0);
  const double zzmax[6] = {1, 1, 9, 2, 0, 0};
  EXPECT_EQ(max_principal(zzmax), 9.0);
  const double shear[6] = {0, 0, 0, 0, 0, 4};    // general path: +-4 and 0
  EXPECT_NEAR(max_principal(shear), 4.0, 1e-14);
  const double comp[6] = {-1, -2, -3, 0, 0, 0};
  EXPECT_EQ(max_principal(comp), -1.0);
}

// The closed form (Eigen's computeDirect) against the Jacobi sweeps: the
// same eigenvalues to rounding of |s|, the same spectral decomposition
// (sum_k l_k e_k e_k^T, which does not depend on the basis chosen inside a
// repeated eigenvalue), orthonormal vectors. The tensors composed from a
// known spectrum (R diag(l) R^T) also check both solvers against that
// spectrum, independently of each other.
void direct(const double *s, double *e, double (*v)[3]) { principal_stress_direct(s, e, v); }
const double kIdentity[6] = {1, 1, 1, 0, 0, 0};

TEST(Principal, DirectMatchesJacobi)
{
  std::srand(31);
  const double spectra[][3] = {{3, 1, -2},   {5, 5, -1},   {2, -4, -4},     {7, 7, 7},
                               {1, 1e-9, 0}, {1, 0, 0},    {0, 0, 0},       {1e8, -1e8, 1},
                               {1, 1 + 1e-12, -1}, {-1e-3, 2e6, 2e6 + 1e-4}};
  for (int t = 0; t < 3000; ++t) {
    double s[6];
    double known[3] = {0, 0, 0};    // the spectrum s was composed from, sorted down
    const bool composed = t >= 1000;
    if (!composed) {
      const double mag = std::pow(10.0, 6.0 * urand());
      for (double &x : s) x = mag * urand();
    } else {
      double R[3][3];
      random_rotation(R);
      compose(R, spectra[t % 10], s);
      for (int k = 0; k < 3; ++k) known[k] = spectra[t % 10][k];
      std::sort(known, known + 3, [](double a, double b) { return a > b; });
    }
    if (t % 7 == 3) {    // shifted: nearly isotropic, the spread small against |s|
      for (int k = 0; k < 6; ++k) s[k] += 1e4 * kIdentity[k];
      for (double &l : known) l += 1e4;
    }
    double ej[3], vj[3][3], ed[3], vd[3][3], lo[3];
    principal_stress_jacobi(s, ej, vj);
    principal_stress_direct(s, ed, vd);
    principal_values_direct(s, lo);
    check_round_trip(s, direct, 1e-12);
    const double scale = frob(s) > 0 ? frob(s) : 1.0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ed[k], ej[k], 1e-13 * scale) << t << " " << k;
      // the trigonometric roots alone: ~1e-8 |s| near a repeated eigenvalue
      EXPECT_NEAR(lo[2 - k], ej[k], 1e-7 * scale) << t << " " << k;
    }
    // tensile part sum_{l>0} l e e^T, the quantity the artificial stress needs
    double pj[6] = {0, 0, 0, 0, 0, 0}, pd[6] = {0, 0, 0, 0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const double lj = ej[k] > 0 ? ej[k] : 0.0, ld = ed[k] > 0 ? ed[k] : 0.0;
      const int a[6] = {0, 1, 2, 0, 0, 1}, b[6] = {0, 1, 2, 1, 2, 2};
      for (int c = 0; c < 6; ++c) {
        pj[c] += lj * vj[k][a[c]] * vj[k][b[c]];
        pd[c] += ld * vd[k][a[c]] * vd[k][b[c]];
      }
    }
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(pd[c], pj[c], 1e-12 * scale) << t << " " << c;
    // invariants, from s directly: trace and determinant
    double m[3][3];
    sym_to_matrix(s, m);
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
        m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
        m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    EXPECT_NEAR(ed[0] + ed[1] + ed[2], s[0] + s[1] + s[2], 1e-13 * scale) << t;
    EXPECT_NEAR(ed[0] * ed[1] * ed[2], det, 1e-12 * scale * scale * scale) << t;
    if (composed) {
      // composing rounds s to ~1e-16 |s|: the eigenvalues move by as much
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(ed[k], known[k], 1e-13 * scale) << t << " " << k;
        EXPECT_NEAR(ej[k], known[k], 1e-13 * scale) << t << " " << k;
      }
    }
  }
}
