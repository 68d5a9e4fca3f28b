// SPDX-License-Identifier: BSD-3-Clause
// OpenSCAD text through the importer and CSG -> mesh: checks shared by the tests of its
// node kinds.
#ifndef csgOpenSCADCheck_h
#define csgOpenSCADCheck_h

#include "csgSceneOpenSCAD.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"
#include "csgTreeToMesh.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace csgtest
{
/**
 * Whether facet f of `m` is a simple polygon: no corner twice, and seen along its normal
 * (Newell's) no two edges that do not follow each other meet, nor two that do fold back.
 */
inline bool SimpleFacet(const csg::Mesh& m, int64_t f)
{
  const int64_t* ids = &m.FacetVertices[m.FacetOffsets[f]];
  const int64_t n = m.FacetOffsets[f + 1] - m.FacetOffsets[f];
  auto at = [&](int64_t k) { return &m.Points[3 * ids[((k % n) + n) % n]]; };
  double normal[3] = { 0, 0, 0 };
  for (int64_t k = 0; k < n; ++k)
  {
    const double *a = at(k), *b = at(k + 1);
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3, l = (i + 2) % 3;
      normal[i] += (a[j] - b[j]) * (a[l] + b[l]);
    }
  }
  const int drop = std::fabs(normal[0]) > std::fabs(normal[1])
    ? (std::fabs(normal[0]) > std::fabs(normal[2]) ? 0 : 2)
    : (std::fabs(normal[1]) > std::fabs(normal[2]) ? 1 : 2);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  auto orient = [&](const double* a, const double* b, const double* c) {
    const double d = (b[u] - a[u]) * (c[v] - a[v]) - (b[v] - a[v]) * (c[u] - a[u]);
    return (d > 0) - (d < 0);
  };
  auto between = [&](const double* a, const double* b, const double* c) { // c on segment ab
    return std::min(a[u], b[u]) <= c[u] && c[u] <= std::max(a[u], b[u]) &&
      std::min(a[v], b[v]) <= c[v] && c[v] <= std::max(a[v], b[v]);
  };
  for (int64_t i = 0; i < n; ++i)
  {
    for (int64_t j = i + 1; j < n; ++j)
    {
      if (ids[i] == ids[j])
      {
        return false;
      }
    }
  }
  for (int64_t i = 0; n > 3 && i < n; ++i)
  {
    // Consecutive edges fold back where they run along one line in opposite directions.
    const double *a = at(i - 1), *b = at(i), *c = at(i + 1);
    if (orient(a, b, c) == 0 && (c[u] - b[u]) * (b[u] - a[u]) + (c[v] - b[v]) * (b[v] - a[v]) < 0)
    {
      return false;
    }
    for (int64_t j = i + 2; j < n; ++j)
    {
      if ((j + 1) % n == i)
      {
        continue; // adjacent
      }
      const double *p = at(i), *q = at(i + 1), *r = at(j), *s = at(j + 1);
      const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p),
                o4 = orient(r, s, q);
      if ((o1 != o2 && o3 != o4) || (o1 == 0 && between(p, q, r)) ||
        (o2 == 0 && between(p, q, s)) || (o3 == 0 && between(r, s, p)) ||
        (o4 == 0 && between(r, s, q)))
      {
        return false;
      }
    }
  }
  return true;
}

/** The model meshes closed, in simple polygons, with `expected` volume (1e-9 relative) and, where
 * zLo and zHi are given, its root box spans exactly that range of z. */
inline void CheckOpenSCADVolume(const char* name, const std::string& openscad, double expected,
  double zLo = NAN, double zHi = NAN)
{
  csg::Scene scene;
  std::vector<csg::OpenSCADFacets> facets;
  std::string error;
  if (!csg::ReadSceneOpenSCAD(openscad, scene, &error, &facets))
  {
    CSG_CHECK(false, "%s: %s", name, error.c_str());
    return;
  }
  csg::TreeToMeshOptions options;
  options.PrimitiveTessellation = csg::OpenSCADTessellations(facets);
  const csg::TreeToMeshResult r = csg::TreeToMesh(scene, options);
  const TopologyReport t =
    CheckTopology(r.Surface.Points, r.Surface.FacetOffsets, r.Surface.FacetVertices);
  CSG_CHECK(r.Ok && r.Errors == 0 && t.IsClosedManifold(), "%s: %s", name, r.ErrorMessage.c_str());
  // Simple polygons only: one with a fin or a repeated corner would be left to consumers to
  // triangulate (VTK, STL writers), which get it wrong.
  for (int64_t f = 0; f < r.Surface.GetNumberOfFacets(); ++f)
  {
    CSG_CHECK(
      SimpleFacet(r.Surface, f), "%s: facet %lld is not a simple polygon", name, (long long)f);
  }
  const double volume = csg::MeshVolume(r.Surface);
  CSG_CHECK(std::abs(volume - expected) <= 1e-9 * expected, "%s: volume %.12g, expected %.12g",
    name, volume, expected);
  if (!std::isnan(zLo))
  {
    const csg::Box& box = scene.Bounds[scene.Root];
    CSG_CHECK(box.lo.z == zLo && box.hi.z == zHi, "%s: z from %g to %g, expected %g to %g", name,
      box.lo.z, box.hi.z, zLo, zHi);
  }
}

/** The importer refuses the model with an error containing `says`. */
inline void CheckOpenSCADRefused(const char* name, const std::string& openscad, const char* says)
{
  csg::Scene scene;
  std::string error;
  const bool read = csg::ReadSceneOpenSCAD(openscad, scene, &error);
  CSG_CHECK(!read && error.find(says) != std::string::npos, "%s: '%s' lacks '%s'", name,
    error.c_str(), says);
}
}

#endif
