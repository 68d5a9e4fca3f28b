// SPDX-License-Identifier: BSD-3-Clause
// Point-in-solid, distance and component count for the visual hull tests: brute force over the
// facets (fan triangles), exact enough and independent of the code under test.
#ifndef csgTestSolid_h
#define csgTestSolid_h

#include "csgGeometry.h"
#include "csgMesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace csgtest
{
/** Generalized winding number: 1 inside a closed outward mesh, 0 outside (solid angles of
 * the fan triangles, Van Oosterom and Strackee). */
inline double WindingNumber(const csg::Mesh& mesh, const csg::Vec3& p)
{
  double total = 0;
  const auto point = [&](int64_t id) { return csg::Vec3(&mesh.Points[3 * id]) - p; };
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const int64_t* v = mesh.FacetVertices.data() + mesh.FacetOffsets[f];
    const int64_t n = mesh.FacetOffsets[f + 1] - mesh.FacetOffsets[f];
    for (int64_t k = 1; k + 1 < n; ++k)
    {
      const csg::Vec3 a = point(v[0]), b = point(v[k]), c = point(v[k + 1]);
      const double la = csg::Norm(a), lb = csg::Norm(b), lc = csg::Norm(c);
      total += 2 *
        std::atan2(csg::Dot(a, csg::Cross(b, c)),
          la * lb * lc + csg::Dot(a, b) * lc + csg::Dot(b, c) * la + csg::Dot(c, a) * lb);
    }
  }
  return total / (4 * 3.14159265358979323846);
}

inline double SegmentDistance(const csg::Vec3& p, const csg::Vec3& a, const csg::Vec3& b)
{
  const csg::Vec3 ab = b - a;
  const double t = std::clamp(csg::Dot(p - a, ab) / std::max(csg::Dot(ab, ab), 1e-300), 0.0, 1.0);
  return csg::Norm(p - (a + t * ab));
}

/** Distance from p to the mesh surface. */
inline double SurfaceDistance(const csg::Mesh& mesh, const csg::Vec3& p)
{
  double best = std::numeric_limits<double>::infinity();
  const auto point = [&](int64_t id) { return csg::Vec3(&mesh.Points[3 * id]); };
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const int64_t* v = mesh.FacetVertices.data() + mesh.FacetOffsets[f];
    const int64_t n = mesh.FacetOffsets[f + 1] - mesh.FacetOffsets[f];
    for (int64_t k = 1; k + 1 < n; ++k)
    {
      const csg::Vec3 a = point(v[0]), b = point(v[k]), c = point(v[k + 1]);
      const csg::Vec3 normal = csg::Normalized(csg::Cross(b - a, c - a));
      const csg::Vec3 q = p - csg::Dot(p - a, normal) * normal; // projection onto the plane
      const bool inside = csg::Dot(csg::Cross(b - a, q - a), normal) >= 0 &&
        csg::Dot(csg::Cross(c - b, q - b), normal) >= 0 &&
        csg::Dot(csg::Cross(a - c, q - c), normal) >= 0;
      best = std::min(best,
        inside ? std::abs(csg::Dot(p - a, normal))
               : std::min({ SegmentDistance(p, a, b), SegmentDistance(p, b, c),
                   SegmentDistance(p, c, a) }));
    }
  }
  return best;
}

/** Connected components of the facets through shared points. */
inline int Components(const csg::Mesh& mesh)
{
  std::vector<int64_t> parent(mesh.GetNumberOfPoints());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int64_t i) {
    while (parent[i] != i)
    {
      i = parent[i] = parent[parent[i]];
    }
    return i;
  };
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    for (int64_t k = mesh.FacetOffsets[f] + 1; k < mesh.FacetOffsets[f + 1]; ++k)
    {
      parent[find(mesh.FacetVertices[k])] = find(mesh.FacetVertices[mesh.FacetOffsets[f]]);
    }
  }
  std::vector<char> used(parent.size(), 0);
  for (int64_t v : mesh.FacetVertices)
  {
    used[v] = 1;
  }
  int count = 0;
  for (size_t i = 0; i < parent.size(); ++i)
  {
    count += used[i] && find(static_cast<int64_t>(i)) == static_cast<int64_t>(i);
  }
  return count;
}
}

#endif
