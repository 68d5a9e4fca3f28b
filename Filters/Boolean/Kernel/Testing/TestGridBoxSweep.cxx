// SPDX-License-Identifier: BSD-3-Clause
// Random axis-aligned boxes with integer corners on a coarse grid, so that many faces of
// different inputs share planes, edges and corners. Each case runs union, first minus the
// rest, xor, min2 and intersection, and must give the exact volume (unit cells inside, counted
// with the same boolean function) and a closed surface (every directed edge walked as often as
// its reverse; solids touching along an edge are fine). Also a sweep tool:
//
//   TestGridBoxSweep [CASES BOXES GRID [SEED [rotated]]]  (no arguments: 100 6 4, then 100 8 6)
//
// `rotated` turns every box by one rotation with rational entries: the faces stay coplanar
// but their coordinates are no longer exact in floating point.
// Prints each failure and the counts, with the seconds the booleans took.
#include "csgBooleanFunction.h"
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"
#include "csgTestTopology.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace
{
/** The number of booleans that fail. */
int Sweep(int cases, int boxes, int grid, unsigned seed, bool rotated)
{
  const double rotation[3][3] = { { 0.36, 0.48, -0.8 }, { -0.8, 0.6, 0 }, { 0.48, 0.64, 0.6 } };
  std::mt19937 engine(seed);
  const std::string difference = "0 - union(1.." + std::to_string(boxes - 1) + ")";
  const std::string expressions[] = { "union", difference, "xor", "min2", "intersection" };
  int failures = 0, runs = 0;
  double seconds = 0;
  for (int c = 0; c < cases; ++c)
  {
    std::vector<std::array<int, 6>> corners(boxes);
    std::vector<csg::Mesh> inputs;
    for (auto& b : corners)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        int lo = static_cast<int>(engine() % grid), hi = static_cast<int>(engine() % grid);
        hi = hi == lo ? lo + 1 : hi;
        b[axis] = std::min(lo, hi);
        b[axis + 3] = std::max(lo, hi);
      }
      const double lo[3] = { double(b[0]), double(b[1]), double(b[2]) };
      const double hi[3] = { double(b[3]), double(b[4]), double(b[5]) };
      inputs.push_back(csg::MakeBox(lo, hi));
      for (size_t p = 0; rotated && p < inputs.back().Points.size(); p += 3)
      {
        double* q = &inputs.back().Points[p];
        const double x = q[0], y = q[1], z = q[2];
        for (int r = 0; r < 3; ++r)
        {
          q[r] = rotation[r][0] * x + rotation[r][1] * y + rotation[r][2] * z;
        }
      }
    }
    for (const std::string& expression : expressions)
    {
      csg::ParseError error;
      const auto f = csg::BooleanFunction::Parse(expression, boxes, &error);
      double cells = 0;
      csg::IndicatorVector inside(boxes);
      for (int x = 0; x <= grid; ++x)
      {
        for (int y = 0; y <= grid; ++y)
        {
          for (int z = 0; z <= grid; ++z)
          {
            for (int i = 0; i < boxes; ++i)
            {
              const auto& b = corners[i];
              inside.Set(i, b[0] <= x && x < b[3] && b[1] <= y && y < b[4] && b[2] <= z && z < b[5]);
            }
            cells += f->Evaluate(inside);
          }
        }
      }
      csg::NaryBooleanOptions options;
      options.Seed = static_cast<uint64_t>(c);
      const auto start = std::chrono::steady_clock::now();
      const csg::NaryBooleanResult r = csg::ComputeNaryBoolean(inputs, *f, options);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double volume = r.Ok ? csgtest::Volume(r.Points, r.PolygonOffsets, r.PolygonVertices) : NAN;
      const int64_t unmatched = r.Ok ? csgtest::UnbalancedEdges(r.PolygonOffsets, r.PolygonVertices) : -1;
      ++runs;
      if (!r.Ok || r.Statistics.Errors != 0 || unmatched != 0 ||
        !(std::fabs(volume - cells) <= 1e-9 * std::max(1.0, cells)))
      {
        ++failures;
        std::printf("case %d %-20s volume %.12g of %g, %lld unmatched edges, %lld errors %s\n", c,
          expression.c_str(), volume, cells, (long long)unmatched, (long long)r.Statistics.Errors,
          r.ErrorMessage.c_str());
      }
    }
  }
  std::printf("%d of %d booleans (%d boxes on a %d-grid%s) not exact and closed; %.2f s in the booleans\n",
    failures, runs, boxes, grid, rotated ? ", rotated" : "", seconds);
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
    std::fprintf(stderr, "usage: %s [CASES BOXES GRID [SEED [rotated]]] (at least 1, 2, 2)\n", argv[0]);
    return 2;
  }
  return Sweep(100, 6, 4, 7, false) + Sweep(100, 8, 6, 7, false) == 0 ? 0 : 1;
}
