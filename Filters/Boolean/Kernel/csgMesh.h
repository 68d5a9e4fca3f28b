// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgMesh_h
#define csgMesh_h

#include <cstdint>
#include <vector>

namespace csg
{
/**
 * One input solid as flat arrays: a closed, consistently oriented polygon mesh
 * (counter-clockwise loops seen from outside, QuickCSG paper §3.1).
 * Facets may be any simple polygon; the topology pass triangulates those that are
 * not planar and convex.
 */
struct Mesh
{
  std::vector<double> Points; // x0 y0 z0 x1 y1 z1 ...
  std::vector<int64_t> FacetOffsets{
    0
  }; // facet f uses FacetVertices[FacetOffsets[f] .. FacetOffsets[f+1])
  std::vector<int64_t> FacetVertices; // point ids

  int64_t GetNumberOfPoints() const { return static_cast<int64_t>(Points.size() / 3); }
  int64_t GetNumberOfFacets() const { return static_cast<int64_t>(FacetOffsets.size()) - 1; }

  int64_t AddPoint(double x, double y, double z)
  {
    Points.push_back(x);
    Points.push_back(y);
    Points.push_back(z);
    return GetNumberOfPoints() - 1;
  }
  void AddFacet(std::initializer_list<int64_t> ids)
  {
    FacetVertices.insert(FacetVertices.end(), ids.begin(), ids.end());
    FacetOffsets.push_back(static_cast<int64_t>(FacetVertices.size()));
  }
  template <class It>
  void AddFacet(It first, It last)
  {
    FacetVertices.insert(FacetVertices.end(), first, last);
    FacetOffsets.push_back(static_cast<int64_t>(FacetVertices.size()));
  }
};

/** Signed volume enclosed by a closed mesh (divergence theorem over fan triangles). */
double MeshVolume(const Mesh& mesh);

/** Total facet area. */
double MeshArea(const Mesh& mesh);
}

#endif
