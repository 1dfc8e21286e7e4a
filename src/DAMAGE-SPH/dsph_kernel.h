// SPH smoothing kernels (LAMMPS-free). W(r,h) = sigma_dim / h^dim * f(r/h),
// compact support 2h. Cubic B-spline after Monaghan (1992); Wendland C2 as
// an option (no pairing instability, smoother gradient).
#ifndef DSPH_KERNEL_H
#define DSPH_KERNEL_H

#include <cmath>

namespace DSPH {

namespace detail {
// A static constexpr member of a template may be defined in a header, so
// Shape::support stays usable by reference (std::max etc.) under C++11.
template <class T> struct Support2 {
  static constexpr double support = 2.0;
};
template <class T> constexpr double Support2<T>::support;

constexpr double kPi = 3.14159265358979323846;
}    // namespace detail

struct CubicSpline : detail::Support2<CubicSpline> {
  static double f(double q)
  {
    if (q < 1.0) return 1.0 - q * q * (1.5 - 0.75 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return 0.25 * t * t * t;
    }
    return 0.0;
  }
  static double dfdq(double q)
  {
    if (q < 1.0) return q * (2.25 * q - 3.0);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * t * t;
    }
    return 0.0;
  }
  // Same shape in every dimension; these let Kernel<> treat both kernels alike.
  static double f(double q, int /*dim*/) { return f(q); }
  static double dfdq(double q, int /*dim*/) { return dfdq(q); }
  static double sigma(int dim)
  {
    return dim == 1 ? 2.0 / 3.0 : (dim == 2 ? 10.0 / (7.0 * detail::kPi) : 1.0 / detail::kPi);
  }
};

struct WendlandC2 : detail::Support2<WendlandC2> {
  // 1D needs its own polynomial: the 2D/3D one is not positive definite in 1D.
  static double f(double q, int dim)
  {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    if (dim == 1) return t * t * t * (1.5 * q + 1.0);
    return t * t * t * t * (2.0 * q + 1.0);
  }
  static double dfdq(double q, int dim)
  {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    if (dim == 1) return -3.0 * q * t * t;
    return -5.0 * q * t * t * t;
  }
  static double sigma(int dim)
  {
    return dim == 1 ? 5.0 / 8.0
                    : (dim == 2 ? 7.0 / (4.0 * detail::kPi) : 21.0 / (16.0 * detail::kPi));
  }
};

template <class Shape> class Kernel {
 public:
  Kernel(int dim, double h) : dim_(dim), h_(h), inv_h_(1.0 / h)
  {
    double hd = h;
    for (int i = 1; i < dim; ++i) hd *= h;
    norm_w_ = Shape::sigma(dim) / hd;
    norm_dw_ = norm_w_ * inv_h_;
  }
  double w(double r) const { return norm_w_ * Shape::f(r * inv_h_, dim_); }
  // <= 0; vanishes at r = 0 (smooth peak) and beyond the support.
  double dwdr(double r) const { return norm_dw_ * Shape::dfdq(r * inv_h_, dim_); }
  // both at once (one q), the same values as w(r) and dwdr(r)
  void w_and_dwdr(double r, double &w, double &dw) const
  {
    const double q = r * inv_h_;
    w = norm_w_ * Shape::f(q, dim_);
    dw = norm_dw_ * Shape::dfdq(q, dim_);
  }
  double cutoff() const { return Shape::support * h_; }
  double h() const { return h_; }
  int dim() const { return dim_; }

 private:
  int dim_;
  double h_, inv_h_;
  double norm_w_, norm_dw_;    // sigma/h^dim and sigma/h^(dim+1), precomputed
};

enum class KernelType { CubicSpline, WendlandC2 };

}    // namespace DSPH

#endif
