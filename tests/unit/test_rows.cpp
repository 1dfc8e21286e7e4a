#include "dsph_pair_loop.h"
#include "dsph_rows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace DSPH;

namespace {

// collects what visit_pairs hands a pass
struct Collect {
  std::vector<int> i, j;
  std::vector<double> r;
  void begin(int) {}
  void pair(int a, int b, double, double, double, double, double rr, bool)
  {
    i.push_back(a);
    j.push_back(b);
    r.push_back(rr);
  }
  void end(int) {}
};

}    // namespace

TEST(Rows, RowsAreContiguousBlocksOfN)
{
  std::vector<double> block(5 * 4);
  Rows<4> rows;
  EXPECT_FALSE(rows);
  rows.data = block.data();
  EXPECT_TRUE(rows);
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 4; ++k) rows[i][k] = 10.0 * i + k;
  for (int n = 0; n < 20; ++n) EXPECT_EQ(block[n], 10.0 * (n / 4) + n % 4);
  EXPECT_EQ(rows[3] - rows[2], 4);
}

// the loop skeleton visits the same pairs, at the same distances, whether
// the positions are a LAMMPS-style double ** or a Rows block
TEST(Rows, PairLoopSameForRowsAndRowPointers)
{
  const double pos[4][3] = {{0, 0, 0}, {0.5, 0, 0}, {0, 0.8, 0.1}, {2.0, 0, 0}};
  std::vector<double> block(4 * 3);
  std::vector<double *> pointers(4);
  Rows<3> rows;
  rows.data = block.data();
  for (int a = 0; a < 4; ++a) {
    pointers[a] = rows[a];
    for (int k = 0; k < 3; ++k) rows[a][k] = pos[a][k];
  }
  // half list: 0 sees 1, 2, 3; 1 sees 2
  const int ilist[2] = {0, 1}, numneigh[4] = {3, 1, 0, 0};
  int n0[3] = {1, 2, 3}, n1[1] = {2};
  int *first[4] = {n0, n1, nullptr, nullptr};
  const int pmat[4] = {0, 0, 0, 0};
  const NeighView nl{2, ilist, numneigh, first, ~0};
  Collect a, b;
  visit_pairs<3, HALF_NEWTON_ON>(nl, pmat, pointers.data(), 1.0, 4, a);
  visit_pairs<3, HALF_NEWTON_ON>(nl, pmat, rows, 1.0, 4, b);
  ASSERT_EQ(a.i.size(), 3u);    // 0-3 is beyond the cutoff
  EXPECT_EQ(a.i, b.i);
  EXPECT_EQ(a.j, b.j);
  EXPECT_EQ(a.r, b.r);
  EXPECT_DOUBLE_EQ(b.r[1], std::sqrt(0.8 * 0.8 + 0.1 * 0.1));
}
