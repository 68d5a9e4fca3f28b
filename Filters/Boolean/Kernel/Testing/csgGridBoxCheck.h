// SPDX-License-Identifier: BSD-3-Clause
// Boolean functions of boxes with integer corners, checked against the unit cells they hold:
// shared by TestGridBoxSweep and the kernel's fuzz target.
#ifndef csgGridBoxCheck_h
#define csgGridBoxCheck_h

#include "csgBooleanFunction.h"
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"
#include "csgTestTopology.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace csgtest
{
using Boxes = std::vector<std::array<int, 6>>;

/**
 * Whether the boolean `expression` of the boxes (integer corners; `rotated`: all turned by one
 * rotation with rational entries) is closed, has no polygon without area, and has a volume
 * within max(absolute, relative x cells) of the unit cells inside; prints why not under `name`.
 */
inline bool ExactAndClosed(const std::string& name, const Boxes& corners,
  const std::string& expression, bool rotated, double absolute, double relative, double& seconds)
{
  const double rotation[3][3] = { { 0.36, 0.48, -0.8 }, { -0.8, 0.6, 0 }, { 0.48, 0.64, 0.6 } };
  const int boxes = static_cast<int>(corners.size());
  std::vector<csg::Mesh> inputs;
  int size = 0;
  for (const auto& b : corners)
  {
    size = std::max({ size, b[3], b[4], b[5] });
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
  csg::ParseError error;
  const auto f = csg::BooleanFunction::Parse(expression, boxes, &error);
  double cells = 0;
  csg::IndicatorVector inside(boxes);
  for (int x = 0; x < size; ++x)
  {
    for (int y = 0; y < size; ++y)
    {
      for (int z = 0; z < size; ++z)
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
  const auto start = std::chrono::steady_clock::now();
  const csg::NaryBooleanResult r = csg::ComputeNaryBoolean(inputs, *f, {});
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double volume = r.Ok ? csgtest::Volume(r.Points, r.PolygonOffsets, r.PolygonVertices) : NAN;
  const int64_t unmatched =
    r.Ok ? csgtest::UnbalancedEdges(r.PolygonOffsets, r.PolygonVertices) : -1;
  // No polygon without area either (a fin the rounding flattened).
  const int64_t flat = r.Ok
    ? csgtest::CheckTopology(r.Points, r.PolygonOffsets, r.PolygonVertices).DegenerateFacets
    : -1;
  if (r.Ok && r.Statistics.Errors == 0 && unmatched == 0 && flat == 0 &&
    std::fabs(volume - cells) <= std::max(absolute, relative * cells))
  {
    return true;
  }
  std::printf("%s %-20s volume %.12g of %g, %lld unmatched edges, %lld without area, "
              "%lld errors %s\n",
    name.c_str(), expression.c_str(), volume, cells, (long long)unmatched, (long long)flat,
    (long long)r.Statistics.Errors, r.ErrorMessage.c_str());
  std::fflush(stdout); // before a fuzz target aborts
  return false;
}

}

#endif
