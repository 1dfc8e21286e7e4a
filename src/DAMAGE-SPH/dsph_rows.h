/* -*- c++ -*- DAMAGE-SPH: per-particle rows of N doubles in one block.
   a[i][k] reads as with LAMMPS' double ** arrays, without their row pointer
   per particle: 8 bytes less per particle and array, and one load less per
   neighbour in the pair loops (the row address is computed). Knows nothing
   of LAMMPS; the styles allocate the block (N x nmax doubles). */

#ifndef DSPH_ROWS_H
#define DSPH_ROWS_H

#include <cstddef>

namespace DSPH {

template <int N> struct Rows {
  static constexpr int cols = N;
  double *data = nullptr;
  double *operator[](int i) const { return data + static_cast<std::size_t>(N) * i; }
  explicit operator bool() const { return data != nullptr; }
};

}    // namespace DSPH

#endif
