// SPDX-License-Identifier: BSD-3-Clause
// Boolean functions of boxes with integer corners, checked against the unit cells they hold:
// shared by TestGridBoxSweep and the kernel's fuzz target.
#ifndef csgGridBoxCheck_h
#define csgGridBoxCheck_h

#include "csgBooleanFunction.h"
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"
#include "csgPlaneGeometry.h"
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
 * How far the volume of a boolean of the inputs may move when the kernel snaps them to its
 * grid: each point by at most half a step along each axis, so each facet by less than a step
 * along its normal, sweeping at most its area times that.
 */
inline double SnapVolumeBound(const std::vector<csg::Mesh>& inputs)
{
  csg::Box box;
  double area = 0;
  for (const csg::Mesh& m : inputs)
  {
    for (int64_t p = 0; p < m.GetNumberOfPoints(); ++p)
    {
      box.Add(csg::Vec3(&m.Points[3 * p]));
    }
    for (int64_t f = 0; f < m.GetNumberOfFacets(); ++f)
    {
      csg::Vec3 twice(0, 0, 0); // Newell's normal: twice the area vector
      for (int64_t c = m.FacetOffsets[f]; c < m.FacetOffsets[f + 1]; ++c)
      {
        const int64_t next = c + 1 < m.FacetOffsets[f + 1] ? c + 1 : m.FacetOffsets[f];
        twice = twice +
          csg::Cross(csg::Vec3(&m.Points[3 * m.FacetVertices[c]]),
            csg::Vec3(&m.Points[3 * m.FacetVertices[next]]));
      }
      area += 0.5 * std::sqrt(csg::Dot(twice, twice));
    }
  }
  return area * std::ldexp(1.0, -csg::SnapGrid::Fit(box).GetExponent());
}

/**
 * Whether the boolean `expression` of the boxes (integer corners; `rotated`: all turned by one
 * rotation with rational entries) is closed, has no polygon without area, and has a volume
 * within max(absolute, relative x cells) of the unit cells inside (rotated: plus what snapping
 * the inputs to the kernel's grid may move); prints why not under `name`.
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
  if (rotated)
  {
    // Off the grid: exact for the inputs as snapped, which moves them.
    absolute += SnapVolumeBound(inputs);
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
