// SPDX-License-Identifier: BSD-3-Clause
// Binary operations against CGAL's corefinement, an independent exact-predicate method:
// same volume to 1e-9 relative and the same surface (every vertex of either result within
// 1e-9 of the bounding-box diagonal from the other).
#include "csgBooleanFunction.h"
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <string>

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Tree =
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>>>;
namespace PMP = CGAL::Polygon_mesh_processing;

/** Polygons fanned into triangles: corefinement takes triangle meshes; all facets here are
 * planar and convex, so the fans are the same surface. */
SurfaceMesh ToSurfaceMesh(const std::vector<double>& points, const std::vector<int64_t>& offsets,
  const std::vector<int64_t>& vertices)
{
  SurfaceMesh mesh;
  std::vector<SurfaceMesh::Vertex_index> ids;
  for (size_t i = 0; i < points.size(); i += 3)
  {
    ids.push_back(mesh.add_vertex({ points[i], points[i + 1], points[i + 2] }));
  }
  for (size_t f = 0; f + 1 < offsets.size(); ++f)
  {
    for (int64_t k = offsets[f] + 1; k + 1 < offsets[f + 1]; ++k)
    {
      mesh.add_face(ids[vertices[offsets[f]]], ids[vertices[k]], ids[vertices[k + 1]]);
    }
  }
  return mesh;
}

SurfaceMesh ToSurfaceMesh(const csg::Mesh& m)
{
  return ToSurfaceMesh(m.Points, m.FacetOffsets, m.FacetVertices);
}

/** Largest distance from a vertex of `from` to the surface `to`. */
double MaxDistance(const SurfaceMesh& from, const SurfaceMesh& to)
{
  Tree tree(faces(to).first, faces(to).second, to);
  tree.accelerate_distance_queries();
  double worst = 0;
  for (const auto v : vertices(from))
  {
    worst = std::max(worst, std::sqrt(tree.squared_distance(from.point(v))));
  }
  return worst;
}

double Diagonal(const SurfaceMesh& mesh)
{
  const auto box = CGAL::bbox_3(mesh.points().begin(), mesh.points().end());
  return std::sqrt(std::pow(box.xmax() - box.xmin(), 2) + std::pow(box.ymax() - box.ymin(), 2) +
    std::pow(box.zmax() - box.zmin(), 2));
}

void Compare(const std::string& name, const csg::Mesh& a, const csg::Mesh& b)
{
  const struct
  {
    const char* Expression;
    const char* Label;
  } operations[] = { { "0 | 1", "union" }, { "0 & 1", "intersection" }, { "0 - 1", "difference" } };
  for (const auto& op : operations)
  {
    csg::ParseError error;
    const auto f = csg::BooleanFunction::Parse(op.Expression, 2, &error);
    CSG_CHECK(f != nullptr, "%s: parse error at %d: %s", op.Expression, error.Column,
      error.Message.c_str());
    if (!f)
    {
      continue;
    }
    SurfaceMesh ca = ToSurfaceMesh(a), cb = ToSurfaceMesh(b), reference;
    const bool done = op.Label[0] == 'u' ? PMP::corefine_and_compute_union(ca, cb, reference)
      : op.Label[0] == 'i'               ? PMP::corefine_and_compute_intersection(ca, cb, reference)
                                         : PMP::corefine_and_compute_difference(ca, cb, reference);
    CSG_CHECK(done, "%s %s: CGAL failed", name.c_str(), op.Label);
    const csg::NaryBooleanResult result = csg::ComputeNaryBoolean({ a, b }, *f, {});
    CSG_CHECK(result.Ok && result.Statistics.Errors == 0, "%s %s: ok %d, %lld errors, %s",
      name.c_str(), op.Label, result.Ok, (long long)result.Statistics.Errors,
      result.ErrorMessage.c_str());
    if (!result.Ok)
    {
      continue;
    }
    const auto topology =
      csgtest::CheckTopology(result.Points, result.PolygonOffsets, result.PolygonVertices);
    CSG_CHECK(
      topology.IsClosedManifold(), "%s %s: output not a closed manifold", name.c_str(), op.Label);

    const SurfaceMesh ours =
      ToSurfaceMesh(result.Points, result.PolygonOffsets, result.PolygonVertices);
    const double volume = PMP::volume(ours), expected = PMP::volume(reference);
    CSG_CHECK(std::abs(volume - expected) <= 1e-9 * std::abs(expected),
      "%s %s: volume %.15g, CGAL %.15g", name.c_str(), op.Label, volume, expected);
    const double tolerance = 1e-9 * Diagonal(reference);
    const double away = MaxDistance(ours, reference), missed = MaxDistance(reference, ours);
    CSG_CHECK(away <= tolerance, "%s %s: an output vertex is %g from CGAL's surface", name.c_str(),
      op.Label, away);
    CSG_CHECK(missed <= tolerance, "%s %s: a CGAL vertex is %g from the output", name.c_str(),
      op.Label, missed);
    std::printf("%-16s %-12s %6lld triangles  volume %.12f (CGAL %.12f)\n", name.c_str(), op.Label,
      (long long)result.GetNumberOfPolygons(), volume, expected);
  }
}
}

int main()
{
  const double origin[3] = { 0, 0, 0 }, shifted[3] = { 0.6, 0.3, 0.2 };
  Compare("sphere-sphere", csg::MakeUVSphere(origin, 1.0, 48, 24),
    csg::MakeUVSphere(shifted, 0.8, 40, 20));

  const double axis[3] = { 0.2, 0.3, 1 };
  const double lo[3] = { -0.3, -0.4, -0.5 }, hi[3] = { 1.6, 0.5, 0.45 };
  Compare("torus-box", csg::MakeTorus(origin, axis, 1.0, 0.35, 48, 16), csg::MakeBox(lo, hi));

  // The box's corner region inside the tilted tube (the torus and box of the xor identity).
  const double tilt[3] = { 0.3, -0.2, 1 }, corner0[3] = { -0.4, -1.2, -0.35 },
               corner1[3] = { 0.9, 0.45, 0.6 };
  Compare("torus-box corner", csg::MakeTorus(origin, tilt, 1.0, 0.35, 40, 16),
    csg::MakeBox(corner0, corner1));

  const double cube[3] = { -0.7, -0.65, -0.6 }, cubeHi[3] = { 0.7, 0.75, 0.8 };
  const double off[3] = { 0.1, -0.15, 0.05 };
  Compare("box-sphere", csg::MakeBox(cube, cubeHi), csg::MakeUVSphere(off, 0.9, 40, 20));

  // Chain links: one passes through the other's hole, its opposite side fuses with the tube.
  const double y[3] = { 0, 1, 0.1 }, linkCenter[3] = { 0.5, 0.05, -0.1 };
  Compare("torus-torus", csg::MakeTorus(origin, axis, 1.0, 0.3, 40, 16),
    csg::MakeTorus(linkCenter, y, 0.8, 0.3, 40, 16));
  return csgtest::Finish("TestCGALAgreement");
}
