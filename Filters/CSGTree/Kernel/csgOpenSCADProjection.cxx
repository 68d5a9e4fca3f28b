// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADProjection.h"

#include "csgBooleanFunction.h"
#include "csgMesh.h"
#include "csgNaryBoolean.h"
#include "csgOpenSCADMeshNodes.h"
#include "csgPaperCases.h"

#include <algorithm>
#include <limits>

namespace csg
{
namespace openscad
{
namespace
{
/** Whether every point of facet f of `m` lies in the plane z = 0 (exactly). */
bool InPlane(const Mesh& m, int64_t f)
{
  for (int64_t k = m.FacetOffsets[f]; k < m.FacetOffsets[f + 1]; ++k)
  {
    if (m.Points[3 * m.FacetVertices[k] + 2] != 0)
    {
      return false;
    }
  }
  return true;
}

/** Facet f's points projected onto z = 0. */
std::vector<Point2> Projected(const double* points, const int64_t* ids, int64_t n)
{
  std::vector<Point2> outline;
  for (int64_t k = 0; k < n; ++k)
  {
    outline.push_back({ points[3 * ids[k]], points[3 * ids[k] + 1] });
  }
  return outline;
}
}

bool Projection(const Scene& scene, const std::vector<OpenSCADFacets>& facets, int32_t node,
  bool cut, Planar& shape, std::string& error)
{
  Mesh surface;
  if (!Surface(scene, facets, node, surface, error))
  {
    return false;
  }
  std::vector<std::vector<Point2>> polygons;
  for (int64_t f = 0; f < surface.GetNumberOfFacets(); ++f)
  {
    if (!cut || InPlane(surface, f))
    {
      const int64_t first = surface.FacetOffsets[f];
      polygons.push_back(Projected(
        surface.Points.data(), &surface.FacetVertices[first], surface.FacetOffsets[f + 1] - first));
    }
  }
  double lo[3], hi[3];
  for (int i = 0; i < 3; ++i)
  {
    lo[i] = std::numeric_limits<double>::infinity();
    hi[i] = -lo[i];
  }
  for (size_t k = 0; k < surface.Points.size(); ++k)
  {
    lo[k % 3] = std::min(lo[k % 3], surface.Points[k]);
    hi[k % 3] = std::max(hi[k % 3], surface.Points[k]);
  }
  if (cut && lo[2] < 0 && hi[2] > 0)
  {
    // The solid crosses the plane: its section there is where it meets the top of a box
    // below the plane, whose pieces in the exact intersection are the section's facets.
    const double boxLo[3] = { lo[0] - 1, lo[1] - 1, lo[2] - 1 };
    const double boxHi[3] = { hi[0] + 1, hi[1] + 1, 0 };
    const std::vector<Mesh> inputs = { surface, MakeBox(boxLo, boxHi) };
    const auto intersection = BooleanFunction::Parse("0 & 1", 2, nullptr);
    NaryBooleanOptions options;
    // The node's mesh, a boolean's rounded result unless the node is a primitive.
    options.RoundedResults = { static_cast<uint8_t>(scene.Nodes[node].Type != NodeType::Primitive),
      0 };
    const NaryBooleanResult r = ComputeNaryBoolean(inputs, *intersection, options);
    if (!r.Ok)
    {
      error = r.ErrorMessage;
      return false;
    }
    for (int64_t p = 0; p < r.GetNumberOfPolygons(); ++p)
    {
      if (InPlane(inputs[r.InputIndex[p]], r.InputCellId[p]))
      {
        const int64_t first = r.PolygonOffsets[p];
        polygons.push_back(
          Projected(r.Points.data(), &r.PolygonVertices[first], r.PolygonOffsets[p + 1] - first));
      }
    }
  }
  shape = UnionOfPolygons(polygons);
  return true;
}
}
}
