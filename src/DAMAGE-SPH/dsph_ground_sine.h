/* -*- c++ -*- DAMAGE-SPH: sinusoidal ground motion (fix dsph/ground sine),
   LAMMPS-free.  Per direction the user gives a sinusoid A sin(2 pi f t +
   phi) of the acceleration, the velocity or the displacement; the motion
   is kept as the acceleration a(t) = acc_amp sin(omega t + acc_phase) and
   integrated in closed form, from rest (v(0) = u(0) = 0) or as the steady
   sinusoid (u relative to t = 0). */

#ifndef DSPH_GROUND_SINE_H
#define DSPH_GROUND_SINE_H

#include <cmath>

namespace DSPH {

class SineGroundMotion {
 public:
  enum class Amplitude { Acceleration, Velocity, Displacement };

  Amplitude amplitude = Amplitude::Acceleration;    // what (A, f, phi) describes
  bool steady = false;                              // start steady instead of from rest

  // the sinusoid of direction c (0, 1, 2) as given; f > 0
  void set(int c, double A, double f, double phi)
  {
    active_[c] = true;
    amp_[c] = A;
    freq_[c] = f;
    phase_[c] = phi;
  }
  bool active(int c) const { return active_[c]; }
  double given_amplitude(int c) const { return amp_[c]; }
  double frequency(int c) const { return freq_[c]; }

  // the acceleration's amplitude, angular frequency and phase from the
  // given sinusoids (after set() and the choice of amplitude)
  void prepare()
  {
    for (int c = 0; c < 3; ++c) {
      if (!active_[c]) continue;
      omega_[c] = 2.0 * M_PI * freq_[c];
      if (amplitude == Amplitude::Acceleration) {
        acc_amp_[c] = amp_[c];
        acc_phase_[c] = phase_[c];
      } else if (amplitude == Amplitude::Velocity) {    // v = A sin -> a = A w cos
        acc_amp_[c] = amp_[c] * omega_[c];
        acc_phase_[c] = phase_[c] + 0.5 * M_PI;
      } else {    // u = A sin -> a = -A w^2 sin
        acc_amp_[c] = amp_[c] * omega_[c] * omega_[c];
        acc_phase_[c] = phase_[c] + M_PI;
      }
    }
  }
  double acceleration_amplitude(int c) const { return acc_amp_[c]; }
  double angular_frequency(int c) const { return omega_[c]; }
  double acceleration_phase(int c) const { return acc_phase_[c]; }

  // a, v and u of the active directions at time t (the others untouched)
  void evaluate(double t, double *a, double *v, double *u) const
  {
    for (int c = 0; c < 3; ++c) {
      if (!active_[c]) continue;
      const double A = acc_amp_[c], w = omega_[c], p = acc_phase_[c];
      const double s = std::sin(w * t + p), co = std::cos(w * t + p);
      const double s0 = std::sin(p), c0 = std::cos(p);
      a[c] = A * s;
      if (steady) {
        v[c] = -A / w * co;
        u[c] = -A / (w * w) * (s - s0);
      } else {
        v[c] = A / w * (c0 - co);
        u[c] = A / w * c0 * t - A / (w * w) * (s - s0);
      }
    }
  }

 private:
  bool active_[3] = {false, false, false};
  double amp_[3] = {0.0, 0.0, 0.0}, freq_[3] = {0.0, 0.0, 0.0}, phase_[3] = {0.0, 0.0, 0.0};
  double acc_amp_[3] = {0.0, 0.0, 0.0}, omega_[3] = {0.0, 0.0, 0.0},
         acc_phase_[3] = {0.0, 0.0, 0.0};
};

}    // namespace DSPH

#endif
