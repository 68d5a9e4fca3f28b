// SPDX-License-Identifier: BSD-3-Clause
// Random axis-aligned boxes with integer corners on a coarse grid, so that many faces of
// different inputs share planes, edges and corners. Each case runs union, first minus the
// rest, xor, min2 and intersection, and must give the exact volume (unit cells inside, counted
// with the same boolean function) and a closed surface (every directed edge walked as often as
// its reverse; solids touching along an edge are fine). Also a sweep tool:
//
//   TestGridBoxSweep [CASES BOXES GRID [SEED [rotated]]]
//
// Without arguments: fixed regression cases, then 100 cases of 6 boxes on a 4-grid and of 8
// on a 6-grid, each as they are and rotated.
//
// `rotated` turns every box by one rotation with rational entries: the faces stay coplanar
// but their coordinates are no longer exact in floating point, so that each box's faces are
// two triangles a little folded, crossing the other boxes' at tiny angles, and the snap to the
// kernel's grid moves them (the volume must be within what that move allows).
// Prints each failure and the counts, with the seconds the booleans took.
#include "csgGridBoxCheck.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace
{
using csgtest::Boxes;
using csgtest::ExactAndClosed;

/** `cases` random sets of boxes, five expressions each; the number of booleans that fail. */
int Sweep(int cases, int boxes, int grid, unsigned seed, bool rotated)
{
  std::mt19937 engine(seed);
  const std::string difference = "0 - union(1.." + std::to_string(boxes - 1) + ")";
  const std::string expressions[] = { "union", difference, "xor", "min2", "intersection" };
  int failures = 0;
  double seconds = 0;
  for (int c = 0; c < cases; ++c)
  {
    Boxes corners(boxes);
    for (auto& b : corners)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        int lo = static_cast<int>(engine() % grid), hi = static_cast<int>(engine() % grid);
        hi = hi == lo ? lo + 1 : hi;
        b[axis] = std::min(lo, hi);
        b[axis + 3] = std::max(lo, hi);
      }
    }
    for (const std::string& expression : expressions)
    {
      failures += !ExactAndClosed(
        "case " + std::to_string(c), corners, expression, rotated, 1e-12, 1e-12, seconds);
    }
  }
  std::printf(
    "%d of %d booleans (%d boxes on a %d-grid%s) not exact and closed; %.2f s in the booleans\n",
    failures, 5 * cases, boxes, grid, rotated ? ", rotated" : "", seconds);
  return failures;
}

/** Fixed cases, to the last bit of the volume. */
int Regressions()
{
  // Cases that left T-junctions along non-manifold edges, points of the coincident-sheet
  // overlay off the grid by GLU's single-precision weights (kept as corners, or placed off
  // the crossing), points the overlay doubled, or coincident sheets of one orientation
  // dropped as if they were a fin.
  const Boxes a = { { 1, 0, 0, 3, 3, 3 }, { 0, 1, 3, 1, 3, 4 }, { 1, 3, 0, 3, 4, 3 },
    { 1, 1, 1, 3, 2, 2 }, { 1, 3, 2, 2, 4, 3 }, { 2, 1, 3, 3, 3, 4 } };
  const struct
  {
    const char* Name;
    Boxes Inputs;
    const char* Expression;
  } grid[] = {
    { "a union", a, "union" },
    { "a difference", a, "0 - union(1..5)" },
    { "b xor",
      { { 3, 1, 2, 4, 2, 3 }, { 0, 2, 0, 1, 3, 2 }, { 2, 1, 0, 3, 2, 2 }, { 0, 3, 0, 1, 4, 3 },
        { 0, 0, 1, 2, 1, 2 }, { 0, 2, 2, 3, 3, 3 } },
      "xor" },
    { "c union",
      { { 1, 3, 1, 2, 4, 3 }, { 2, 2, 0, 3, 3, 3 }, { 0, 1, 2, 2, 2, 3 }, { 0, 2, 1, 1, 3, 2 },
        { 0, 2, 2, 1, 3, 3 }, { 0, 0, 0, 2, 3, 3 } },
      "union" },
    { "d union",
      { { 2, 0, 0, 3, 2, 3 }, { 0, 0, 0, 2, 1, 1 }, { 1, 0, 1, 3, 1, 2 }, { 0, 0, 2, 3, 1, 3 },
        { 2, 0, 0, 3, 2, 3 }, { 0, 0, 0, 1, 2, 2 } },
      "union" },
    { "e min2",
      { { 0, 0, 1, 3, 2, 3 }, { 0, 2, 0, 1, 3, 2 }, { 1, 1, 0, 2, 3, 1 }, { 1, 3, 1, 3, 4, 2 },
        { 0, 1, 0, 3, 2, 3 }, { 0, 0, 1, 2, 3, 2 } },
      "min2" },
    { "f union",
      { { 0, 1, 3, 3, 2, 4 }, { 3, 0, 2, 4, 1, 3 }, { 0, 2, 0, 1, 3, 2 }, { 2, 0, 3, 3, 1, 4 },
        { 0, 3, 2, 1, 4, 3 }, { 0, 0, 0, 3, 3, 1 } },
      "union" },
    { "g union",
      { { 2, 1, 0, 3, 2, 1 }, { 0, 2, 3, 3, 3, 4 }, { 1, 0, 0, 2, 3, 1 }, { 0, 1, 0, 1, 2, 3 },
        { 0, 1, 1, 2, 3, 2 }, { 1, 0, 3, 2, 1, 4 } },
      "union" },
    { "h xor",
      { { 1, 1, 1, 2, 2, 2 }, { 3, 0, 1, 4, 1, 3 }, { 0, 0, 1, 2, 1, 2 }, { 2, 3, 0, 3, 4, 1 },
        { 1, 1, 1, 3, 3, 3 }, { 1, 3, 1, 2, 4, 2 } },
      "xor" },
    { "i min2",
      { { 2, 0, 0, 3, 2, 3 }, { 0, 0, 0, 2, 1, 1 }, { 1, 0, 1, 3, 1, 2 }, { 0, 0, 2, 3, 1, 3 },
        { 2, 0, 0, 3, 2, 3 }, { 0, 0, 0, 1, 2, 2 } },
      "min2" },
    { "k union",
      { { 2, 1, 1, 5, 5, 2 }, { 0, 0, 0, 1, 4, 1 }, { 1, 2, 2, 3, 4, 3 }, { 0, 2, 1, 2, 5, 2 },
        { 0, 0, 3, 3, 4, 4 }, { 2, 2, 0, 5, 3, 2 }, { 0, 0, 1, 5, 2, 5 }, { 2, 1, 0, 5, 4, 5 } },
      "union" },
    { "l union",
      { { 2, 0, 5, 5, 1, 6 }, { 2, 4, 5, 5, 6, 6 }, { 2, 3, 2, 3, 5, 5 }, { 1, 1, 3, 5, 7, 6 },
        { 4, 0, 6, 5, 5, 7 }, { 1, 1, 0, 6, 2, 1 }, { 1, 4, 3, 3, 5, 4 }, { 3, 0, 1, 4, 7, 3 },
        { 2, 1, 6, 3, 7, 7 }, { 1, 0, 2, 2, 4, 6 } },
      "union" },
    { "j xor",
      { { 0, 0, 2, 1, 2, 3 }, { 0, 0, 0, 3, 2, 1 }, { 0, 0, 1, 3, 2, 3 }, { 0, 0, 2, 3, 3, 3 },
        { 0, 1, 0, 1, 2, 1 }, { 1, 2, 1, 2, 3, 2 } },
      "xor" },
  };
  int failures = 0;
  double seconds = 0;
  for (const auto& c : grid)
  {
    failures += !ExactAndClosed(c.Name, c.Inputs, c.Expression, false, 1e-12, 0, seconds);
  }
  // Found by csgFuzzBoolean: inputs 4 and 5 the same box; coincident sheets (a gap the
  // perturbation opened between coplanar facets) whose overlay placed a crossing 7e-9 off
  // (1, 2, 2); and one that left an edge open.
  const struct
  {
    Boxes Inputs;
    const char* Expression;
  } found[] = {
    { { { 0, 1, 0, 2, 2, 4 }, { 1, 0, 0, 2, 1, 4 }, { 0, 0, 0, 1, 1, 2 }, { 0, 1, 0, 1, 2, 4 },
        { 0, 0, 0, 1, 1, 4 }, { 0, 0, 0, 1, 1, 4 } },
      "(((3 ^ (0 ^ 0)) ^ (0 | 3)) ^ (((1 ^ 3) & atleast(5, 0..5)) ^ atleast(1, 0..5)))" },
    { { { 1, 1, 0, 5, 3, 2 }, { 0, 3, 0, 5, 4, 4 }, { 1, 3, 2, 5, 5, 5 }, { 0, 1, 0, 1, 5, 1 },
        { 0, 0, 1, 1, 2, 5 } },
      "union" },
    { { { 4, 3, 0, 5, 4, 3 }, { 0, 2, 0, 5, 3, 4 }, { 0, 0, 3, 2, 4, 4 }, { 0, 0, 0, 5, 3, 1 } },
      "union - atleast(2, 0..3)" },
  };
  for (const auto& c : found)
  {
    failures += !ExactAndClosed("fuzz", c.Inputs, c.Expression, false, 1e-12, 0, seconds);
  }
  std::printf(
    "%d of %zu fixed cases not exact and closed\n", failures, std::size(grid) + std::size(found));
  return failures;
}
}

int main(int argc, char* argv[])
{
  if (argc >= 4 && argc <= 6)
  {
    const int cases = std::atoi(argv[1]), boxes = std::atoi(argv[2]), grid = std::atoi(argv[3]);
    const unsigned seed = argc >= 5 ? static_cast<unsigned>(std::atoi(argv[4])) : 7u;
    const bool rotated = argc == 6 && std::string(argv[5]) == "rotated";
    if (cases >= 1 && boxes >= 2 && grid >= 2 && (argc < 6 || rotated))
    {
      return Sweep(cases, boxes, grid, seed, rotated) == 0 ? 0 : 1;
    }
  }
  if (argc != 1)
  {
    std::fprintf(
      stderr, "usage: %s [CASES BOXES GRID [SEED [rotated]]] (at least 1, 2, 2)\n", argv[0]);
    return 2;
  }
  const int failures = Regressions() + Sweep(100, 6, 4, 7, false) + Sweep(100, 8, 6, 7, false) +
    Sweep(100, 6, 4, 7, true) + Sweep(100, 8, 6, 7, true);
  return failures == 0 ? 0 : 1;
}
