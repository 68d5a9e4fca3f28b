// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADMinkowski.h"

#include "csgBooleanFunction.h"
#include "csgExactTriangulation.h"
#include "csgGeometry.h"
#include "csgNaryBoolean.h"
#include "csgOpenSCADMeshNodes.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/convex_decomposition_3.h>

#include <algorithm>
#include <array>
#include <numeric>

namespace csg
{
namespace openscad
{
namespace
{
using Point3 = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

Point3 PointAt(const std::vector<double>& xyz, size_t i)
{
  return Point3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
}

/**
 * Whether every facet is planar and no point lies outside its plane. A warped facet counts as
 * not convex: its triangulation decides which side it bends to.
 */
bool Convex(const Mesh& surface)
{
  const size_t count = surface.Points.size() / 3;
  for (int64_t f = 0; f < surface.GetNumberOfFacets(); ++f)
  {
    const int64_t* ids = &surface.FacetVertices[surface.FacetOffsets[f]];
    const int64_t n = surface.FacetOffsets[f + 1] - surface.FacetOffsets[f];
    const Point3 a = PointAt(surface.Points, ids[0]);
    int64_t k = 1;
    while (k + 1 < n &&
      CGAL::collinear(a, PointAt(surface.Points, ids[k]), PointAt(surface.Points, ids[k + 1])))
    {
      ++k;
    }
    if (k + 1 >= n)
    {
      continue; // no area: bounds nothing
    }
    const Point3 b = PointAt(surface.Points, ids[k]), c = PointAt(surface.Points, ids[k + 1]);
    for (int64_t j = 1; j < n; ++j)
    {
      if (CGAL::orientation(a, b, c, PointAt(surface.Points, ids[j])) != CGAL::COPLANAR)
      {
        return false;
      }
    }
    for (size_t i = 0; i < count; ++i)
    {
      if (CGAL::orientation(a, b, c, PointAt(surface.Points, i)) == CGAL::POSITIVE)
      {
        return false;
      }
    }
  }
  return true;
}

/** The corners of the hull of `points` (none when they span no volume). */
std::vector<double> HullCorners(const std::vector<double>& points)
{
  const auto hull = ConvexHull(points);
  return hull ? hull->Polygons().Points : std::vector<double>();
}
}

bool ConvexPieces(const Mesh& surface, std::vector<std::vector<double>>& pieces, std::string& error)
{
  using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<Exact::Point_3>;
  SurfaceMesh exact;
  std::vector<SurfaceMesh::Vertex_index> vertices;
  for (size_t i = 0; i + 2 < surface.Points.size(); i += 3)
  {
    vertices.push_back(exact.add_vertex(
      Exact::Point_3(surface.Points[i], surface.Points[i + 1], surface.Points[i + 2])));
  }
  // Nef polyhedra take planar facets only: each polygon goes in as triangles of its plane.
  std::vector<Vec3> points;
  std::vector<int32_t> triangles;
  bool manifold = true;
  for (int64_t f = 0; f < surface.GetNumberOfFacets() && manifold; ++f)
  {
    const int64_t* ids = &surface.FacetVertices[surface.FacetOffsets[f]];
    const int32_t n = static_cast<int32_t>(surface.FacetOffsets[f + 1] - surface.FacetOffsets[f]);
    points.clear();
    Vec3 normal;
    for (int32_t k = 0; k < n; ++k)
    {
      points.emplace_back(&surface.Points[3 * ids[k]]);
    }
    for (int32_t k = 0; k < n; ++k)
    {
      normal = normal + Cross(points[k], points[(k + 1) % n]);
    }
    triangles.clear();
    std::vector<int32_t> loop(n);
    std::iota(loop.begin(), loop.end(), 0);
    if (n == 3)
    {
      triangles = loop;
    }
    else if (!TriangulateWinding({ 0, n }, loop, points.data(), normal, false, false, triangles))
    {
      error = "a facet does not tessellate";
      return false;
    }
    for (size_t t = 0; t < triangles.size() && manifold; t += 3)
    {
      manifold = exact.add_face(vertices[ids[triangles[t]]], vertices[ids[triangles[t + 1]]],
                   vertices[ids[triangles[t + 2]]]) != SurfaceMesh::null_face();
    }
  }
  // Exact meshes may hold triangles of no area (fins the rounding flattened), which a Nef
  // polyhedron cannot take: collapsed first, exactly.
  namespace PMP = CGAL::Polygon_mesh_processing;
  manifold = manifold && CGAL::is_closed(exact) && PMP::remove_degenerate_faces(exact);
  for (const auto face : exact.faces())
  {
    manifold = manifold && !PMP::is_degenerate_triangle_face(face, exact);
  }
  if (!manifold || !CGAL::is_closed(exact) || !CGAL::is_valid_polygon_mesh(exact))
  {
    error = "its surface is not a closed 2-manifold";
    return false;
  }
  // A Nef polyhedron fills each closed shell whichever way it faces: the solid is the shells'
  // symmetric difference, which takes cavities (and solids inside them) out again.
  using Nef = CGAL::Nef_polyhedron_3<Exact>;
  exact.collect_garbage();
  std::vector<SurfaceMesh> shells;
  PMP::split_connected_components(exact, shells);
  Nef nef;
  for (SurfaceMesh& shell : shells)
  {
    nef ^= Nef(shell);
  }
  CGAL::convex_decomposition_3(nef);
  // The first volume is the outside.
  for (auto volume = ++nef.volumes_begin(); volume != nef.volumes_end(); ++volume)
  {
    if (!volume->mark())
    {
      continue;
    }
    CGAL::Polyhedron_3<Exact> piece;
    nef.convert_inner_shell_to_polyhedron(volume->shells_begin(), piece);
    std::vector<double>& xyz = pieces.emplace_back();
    for (auto p = piece.points_begin(); p != piece.points_end(); ++p)
    {
      xyz.push_back(CGAL::to_double(p->x()));
      xyz.push_back(CGAL::to_double(p->y()));
      xyz.push_back(CGAL::to_double(p->z()));
    }
  }
  // Nef's volumes come in an order of memory addresses, and the union of the sums' hulls is
  // perturbed in the order of its inputs: pieces in an order of their corners instead, so that
  // every run gives one answer.
  for (std::vector<double>& xyz : pieces)
  {
    std::vector<std::array<double, 3>> corners;
    for (size_t i = 0; i < xyz.size(); i += 3)
    {
      corners.push_back({ xyz[i], xyz[i + 1], xyz[i + 2] });
    }
    std::sort(corners.begin(), corners.end());
    xyz.clear();
    for (const auto& c : corners)
    {
      xyz.insert(xyz.end(), c.begin(), c.end());
    }
  }
  std::sort(pieces.begin(), pieces.end());
  return true;
}

std::shared_ptr<const MeshLeaf> Minkowski(const Scene& scene,
  const std::vector<OpenSCADFacets>& facets, const std::vector<int32_t>& children,
  const double placement[3], std::string& error)
{
  std::vector<std::vector<double>> sum; // convex pieces of the sum so far, by their corners
  for (size_t k = 0; k < children.size(); ++k)
  {
    Mesh surface;
    if (!Surface(scene, facets, children[k], surface, error))
    {
      return nullptr;
    }
    if (surface.GetNumberOfFacets() == 0)
    {
      continue; // empty once meshed: OpenSCAD leaves it out of the sum
    }
    // Sphere, cube and cylinder are convex by construction, even where rounding moved their
    // facets' points off a common plane; anything else is checked.
    const Node& node = scene.Nodes[children[k]];
    const bool analytic = node.Type == NodeType::Primitive &&
      scene.Primitives[node.Primitive].Type != PrimitiveType::Mesh;
    std::vector<std::vector<double>> pieces;
    if (analytic || Convex(surface))
    {
      pieces.push_back(std::move(surface.Points));
    }
    else if (!ConvexPieces(surface, pieces, error))
    {
      error = "child " + std::to_string(k + 1) + ": " + error;
      return nullptr;
    }
    if (sum.empty())
    {
      for (const auto& piece : pieces)
      {
        sum.push_back(HullCorners(piece));
      }
      continue;
    }
    std::vector<std::vector<double>> next;
    for (const auto& a : sum)
    {
      for (const auto& b : pieces)
      {
        std::vector<double> sums;
        sums.reserve(a.size() * b.size() / 3);
        for (size_t i = 0; i < a.size(); i += 3)
        {
          for (size_t j = 0; j < b.size(); j += 3)
          {
            for (int c = 0; c < 3; ++c)
            {
              sums.push_back(a[i + c] + (b[j + c] - placement[c]));
            }
          }
        }
        next.push_back(HullCorners(sums));
      }
    }
    sum = std::move(next);
  }
  std::vector<Mesh> hulls;
  for (const auto& piece : sum)
  {
    if (const auto hull = ConvexHull(piece))
    {
      hulls.push_back(hull->Polygons());
    }
  }
  if (hulls.size() <= 1)
  {
    return hulls.empty() ? nullptr : MeshLeaf::Make(std::move(hulls[0]), nullptr);
  }
  const auto all = BooleanFunction::Parse("union", static_cast<int>(hulls.size()), nullptr);
  const NaryBooleanResult r = ComputeNaryBoolean(hulls, *all, NaryBooleanOptions());
  if (!r.Ok)
  {
    error = r.ErrorMessage;
    return nullptr;
  }
  Mesh united;
  united.Points = r.Points;
  united.FacetOffsets = r.PolygonOffsets;
  united.FacetVertices = r.PolygonVertices;
  return MeshLeaf::Make(std::move(united), &error);
}
}
}
