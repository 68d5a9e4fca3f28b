// SPDX-License-Identifier: BSD-3-Clause
#include "csgHullCandidates.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace csg
{
namespace openscad
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr int Directions = 26;
// Shewchuk's o3derrboundA, (7 + 56 eps) eps with eps = 2^-53, rounded up: the most that
// orient3d's floating-point determinant can be off, relative to its permanent, when all nine
// differences are taken from one point. The terms here are the same, grouped along the
// query's row instead of a column.
constexpr double OrientErrorBound = 7.7716e-16;
constexpr size_t Chunk = 1 << 14;

/** Direction k of (i, j, l) in {-1, 0, 1}^3 without (0, 0, 0). */
std::array<int, 3> Direction(int k)
{
  const int code = k < 13 ? k : k + 1; // skip the centre, code 13
  return { code % 3 - 1, code / 3 % 3 - 1, code / 9 - 1 };
}

/** The farthest point along each direction (the first of equals), by index. */
struct Extremes
{
  std::array<double, Directions> Value;
  std::array<size_t, Directions> Index;
  Extremes()
  {
    this->Value.fill(-std::numeric_limits<double>::infinity());
    this->Index.fill(0);
  }
  void Add(const HullPoint& p, size_t i)
  {
    for (int k = 0; k < Directions; ++k)
    {
      const std::array<int, 3> d = Direction(k);
      const double value = d[0] * p.x() + d[1] * p.y() + d[2] * p.z();
      if (value > this->Value[k])
      {
        this->Value[k] = value;
        this->Index[k] = i;
      }
    }
  }
  void Join(const Extremes& o)
  {
    for (int k = 0; k < Directions; ++k)
    {
      if (o.Value[k] > this->Value[k] ||
        (o.Value[k] == this->Value[k] && o.Index[k] < this->Index[k]))
      {
        this->Value[k] = o.Value[k];
        this->Index[k] = o.Index[k];
      }
    }
  }
};

/** A face (a, b, c) of the inner polytope, outward: orient3d(a, b, c, p) < 0 for p inside.
 * Its minors (of b - a and c - a along each axis) and their permanents are the query's
 * cofactors. */
struct Face
{
  HullPoint A, B, C;
  double Minor[3], Permanent[3];

  Face(const HullPoint& a, const HullPoint& b, const HullPoint& c)
    : A(a)
    , B(b)
    , C(c)
  {
    const double u[3] = { b.x() - a.x(), b.y() - a.y(), b.z() - a.z() };
    const double v[3] = { c.x() - a.x(), c.y() - a.y(), c.z() - a.z() };
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      this->Minor[i] = u[j] * v[k] - u[k] * v[j];
      this->Permanent[i] = std::fabs(u[j] * v[k]) + std::fabs(u[k] * v[j]);
    }
  }

  /** p strictly behind the face, exactly. */
  bool Behind(const HullPoint& p) const
  {
    const double w[3] = { p.x() - this->A.x(), p.y() - this->A.y(), p.z() - this->A.z() };
    const double det = w[0] * this->Minor[0] + w[1] * this->Minor[1] + w[2] * this->Minor[2];
    const double permanent = std::fabs(w[0]) * this->Permanent[0] +
      std::fabs(w[1]) * this->Permanent[1] + std::fabs(w[2]) * this->Permanent[2];
    const double bound = OrientErrorBound * permanent;
    if (det < -bound || det > bound)
    {
      return det < 0;
    }
    return CGAL::orientation(this->A, this->B, this->C, p) == CGAL::NEGATIVE;
  }
};

/** Whether the points span a volume: four of them not on one plane. */
bool SpanVolume(const std::vector<HullPoint>& p)
{
  for (size_t b = 1; b < p.size(); ++b)
  {
    for (size_t c = b + 1; c < p.size(); ++c)
    {
      if (CGAL::collinear(p[0], p[b], p[c]))
      {
        continue;
      }
      for (size_t d = c + 1; d < p.size(); ++d)
      {
        if (!CGAL::coplanar(p[0], p[b], p[c], p[d]))
        {
          return true;
        }
      }
      return false; // all on the plane of p[0], p[b], p[c]
    }
  }
  return false;
}
}

std::vector<HullPoint> HullCandidates(const std::vector<HullPoint>& points)
{
  const Extremes extremes = tbb::parallel_reduce(
    tbb::blocked_range<size_t>(0, points.size(), Chunk), Extremes(),
    [&](const tbb::blocked_range<size_t>& r, Extremes e) {
      for (size_t i = r.begin(); i < r.end(); ++i)
      {
        e.Add(points[i], i);
      }
      return e;
    },
    [](Extremes a, const Extremes& b) {
      a.Join(b);
      return a;
    });
  std::vector<HullPoint> corners;
  for (int k = 0; k < Directions && !points.empty(); ++k)
  {
    corners.push_back(points[extremes.Index[k]]);
  }
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  if (!SpanVolume(corners))
  {
    return points;
  }
  CGAL::Surface_mesh<HullPoint> inner;
  CGAL::convex_hull_3(corners.begin(), corners.end(), inner);
  std::vector<Face> faces;
  for (const auto f : inner.faces())
  {
    const auto h = inner.halfedge(f);
    faces.emplace_back(inner.point(inner.source(h)), inner.point(inner.target(h)),
      inner.point(inner.target(inner.next(h))));
  }

  // Chunks keep their points in order, joined in chunk order: the same list on any threads.
  const size_t chunks = (points.size() + Chunk - 1) / Chunk;
  std::vector<std::vector<HullPoint>> kept(chunks);
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
    const size_t end = std::min(points.size(), (c + 1) * Chunk);
    for (size_t i = c * Chunk; i < end; ++i)
    {
      const HullPoint& p = points[i];
      if (!std::all_of(faces.begin(), faces.end(), [&](const Face& f) { return f.Behind(p); }))
      {
        kept[c].push_back(p);
      }
    }
  });
  std::vector<HullPoint> candidates;
  for (const std::vector<HullPoint>& k : kept)
  {
    candidates.insert(candidates.end(), k.begin(), k.end());
  }
  return candidates;
}
}
}
