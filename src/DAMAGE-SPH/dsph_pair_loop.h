/* -*- c++ -*- DAMAGE-SPH: the one neighbour-loop skeleton of every SPH
   pass (rates, kernel moment, forces) and the one dispatch that turns the
   run-time choices (kernel, dimension, list kind, pass options) into
   template arguments. Knows nothing of LAMMPS: the styles hand in the raw
   neighbour-list arrays. */

#ifndef DSPH_PAIR_LOOP_H
#define DSPH_PAIR_LOOP_H

#include "dsph_kernel.h"

#include <cmath>
#include <type_traits>

// the passes' per-pair bodies must be inlined into the loop skeleton for
// it to cost what a hand-written loop costs
#if defined(__GNUC__)
#define DSPH_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define DSPH_ALWAYS_INLINE inline
#endif

namespace DSPH {

// a neighbour list as the loops read it (LAMMPS' NeighList fields)
struct NeighView {
  int inum;
  const int *ilist;
  const int *numneigh;
  int *const *firstneigh;
  int neighmask;    // bits of a neighbour index that are the index
};

// how each pair is visited: a half list with newton off (the pair is seen
// once and ghosts are not updated), with newton on (ghosts too, then
// reverse communication), or a full list (each pair twice, i only)
enum ListKind { HALF_NEWTON_OFF = 0, HALF_NEWTON_ON = 1, FULL_LIST = 2 };

// Visits the pairs (i, j) closer than the cutoff among particles of a
// material (pmat >= 0) at positions x:
//   pass.begin(i); pass.pair(i, j, dx, dy, dz, rsq, r, jown) ...; pass.end(i)
// with (dx, dy, dz) = x_i - x_j and jown: the pass also updates j. In 2D
// (DIM 2) the z arithmetic is left out: every particle sits at z = 0.
// x: anything with x[i][k] (LAMMPS' double ** or DSPH::Rows)
template <int DIM, int LIST, class Pass, class Positions>
DSPH_ALWAYS_INLINE void visit_pairs(const NeighView &nl, const int *pmat, const Positions &x,
                        double cutsq, int nlocal, Pass &pass)
{
  for (int ii = 0; ii < nl.inum; ++ii) {
    const int i = nl.ilist[ii];
    if (pmat[i] < 0) continue;
    pass.begin(i);
    const double xi = x[i][0], yi = x[i][1], zi = (DIM == 3) ? x[i][2] : 0.0;
    const int *jlist = nl.firstneigh[i];
    const int jnum = nl.numneigh[i];
    for (int jj = 0; jj < jnum; ++jj) {
      const int j = jlist[jj] & nl.neighmask;
      if (pmat[j] < 0) continue;
      const double dxij = xi - x[j][0], dyij = yi - x[j][1];
      const double dzij = (DIM == 3) ? zi - x[j][2] : 0.0;
      const double rsq = dxij * dxij + dyij * dyij + ((DIM == 3) ? dzij * dzij : 0.0);
      if (rsq >= cutsq || rsq == 0.0) continue;
      const bool jown = LIST == HALF_NEWTON_ON || (LIST == HALF_NEWTON_OFF && j < nlocal);
      pass.pair(i, j, dxij, dyij, dzij, rsq, std::sqrt(rsq), jown);
    }
    pass.end(i);
  }
}

// M += c a (x) g, row major 3x3; in 2D only the xy block (the rest is 0)
template <int DIM>
inline void add_outer(double *M, double c, double ax, double ay, double az, double gx, double gy,
                      double gz)
{
  M[0] += c * ax * gx; M[1] += c * ax * gy;
  M[3] += c * ay * gx; M[4] += c * ay * gy;
  if (DIM == 3) {
    M[2] += c * ax * gz;
    M[5] += c * ay * gz;
    M[6] += c * az * gx; M[7] += c * az * gy; M[8] += c * az * gz;
  }
}

// the kernel shape of a KernelType value, as a template argument
template <int K>
using ShapeOf = typename std::conditional<K == (int) KernelType::CubicSpline, CubicSpline,
                                          WendlandC2>::type;

// A run-time choice among N values 0 .. N-1.
template <int N> struct Choice {
  int value;
  explicit Choice(int v) : value(v) {}
};

namespace detail {
  template <int... V> struct Picked {};

  template <class Body, int... V> inline void run_picked(Body &body, Picked<V...>)
  {
    body.template run<V...>();
  }
  template <class Body, int... V, int N, class... Rest>
  inline void run_picked(Body &body, Picked<V...> picked, Choice<N> c, Rest... rest);

  template <int N, int K> struct PickValue {
    template <class Body, int... V, class... Rest>
    static void go(Body &body, Picked<V...> picked, int value, Rest... rest)
    {
      if (value == K)
        run_picked(body, Picked<V..., K>(), rest...);
      else
        PickValue<N, K + 1>::go(body, picked, value, rest...);
    }
  };
  // a value out of range runs nothing (the styles check their settings)
  template <int N> struct PickValue<N, N> {
    template <class Body, int... V, class... Rest>
    static void go(Body &, Picked<V...>, int, Rest...)
    {
    }
  };

  template <class Body, int... V, int N, class... Rest>
  inline void run_picked(Body &body, Picked<V...> picked, Choice<N> c, Rest... rest)
  {
    (void) picked;
    PickValue<N, 0>::go(body, Picked<V...>(), c.value, rest...);
  }
}    // namespace detail

// dispatch(body, Choice<2>(a), Choice<3>(b)) calls body.run<a, b>(): every
// combination is compiled once, the run-time branch is taken once per pass
template <class Body, class... Choices> inline void dispatch(Body &body, Choices... choices)
{
  detail::run_picked(body, detail::Picked<>(), choices...);
}

}    // namespace DSPH

#endif
