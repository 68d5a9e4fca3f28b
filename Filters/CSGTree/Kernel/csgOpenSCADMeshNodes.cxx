// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADMeshNodes.h"

#include "csgExactTriangulation.h"
#include "csgHullCandidates.h"
#include "csgTreeToMesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <string>

namespace csg
{
namespace openscad
{
namespace
{
/** The vector literal `v` of numbers, else a failure naming `what`. */
const std::vector<Value>& Items(
  const Arguments& args, const Value& v, const char* name, const char* what)
{
  if (v.Type != Value::Kind::Vector)
  {
    args.Wrong(v, name, what);
  }
  return v.Items;
}

using Point3 = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

/** Whether only unions lie between `node` and its leaves. */
bool UnionOfLeaves(const Scene& scene, int32_t node)
{
  return VisitPostOrder(
    scene, node, [](int32_t) { return true; },
    [&](int32_t n) { return scene.Nodes[n].Type == NodeType::Union; });
}
}

bool Surface(const Scene& scene, const std::vector<OpenSCADFacets>& facets, int32_t node,
  Mesh& surface, std::string& error)
{
  if (scene.Nodes[node].Type == NodeType::Primitive)
  {
    std::vector<int32_t> faceIds;
    const int32_t p = scene.Nodes[node].Primitive;
    surface =
      TessellatePrimitive(scene.Primitives[p], OpenSCADTessellation(facets[p]), Box(), faceIds);
    return true;
  }
  std::vector<int32_t> kept;
  Scene sub = Subtree(scene, node, &kept);
  TreeToMeshOptions options;
  for (const int32_t p : kept)
  {
    options.PrimitiveTessellation.push_back(OpenSCADTessellation(facets[p]));
  }
  if (!sub.Finalize(&error))
  {
    return false;
  }
  options.GroupingFactor = 0;
  TreeToMeshResult r = TreeToMesh(sub, options);
  if (!r.Ok)
  {
    error = r.ErrorMessage;
    return false;
  }
  surface = std::move(r.Surface);
  return true;
}

std::shared_ptr<const MeshLeaf> Polyhedron(
  const Arguments& args, const double transform[12], int line, int column)
{
  const Value* points = args.Get("points", 0);
  const Value* faces = args.Get("faces", 1);
  if (!faces)
  {
    faces = args.Get("triangles");
  }
  if (!points || !faces || (faces->Type == Value::Kind::Vector && faces->Items.empty()))
  {
    return nullptr; // OpenSCAD renders nothing, with a warning
  }
  Mesh polygons;
  for (const Value& p : Items(args, *points, "points", "a vector of [x, y, z]"))
  {
    const auto& xyz = Items(args, p, "points", "a vector of [x, y, z]");
    if (xyz.size() != 3)
    {
      args.Wrong(p, "points", "a vector of [x, y, z]");
    }
    double q[3];
    for (int k = 0; k < 3; ++k)
    {
      if (xyz[k].Type != Value::Kind::Number || !std::isfinite(xyz[k].Number))
      {
        args.Wrong(xyz[k], "points", "a vector of [x, y, z] of finite numbers");
      }
      q[k] = xyz[k].Number;
    }
    const Vec3 w = TransformPoint(transform, Vec3(q));
    polygons.AddPoint(w.x, w.y, w.z);
  }
  const int64_t count = polygons.GetNumberOfPoints();
  for (const Value& f : Items(args, *faces, "faces", "a vector of faces"))
  {
    const auto& ids = Items(args, f, "faces", "a vector of faces, each a vector of point ids");
    // Clockwise seen from outside in OpenSCAD: reversed into the counter-clockwise order.
    for (auto id = ids.rbegin(); id != ids.rend(); ++id)
    {
      if (id->Type != Value::Kind::Number || id->Number != std::floor(id->Number) ||
        id->Number < 0 || id->Number >= double(count))
      {
        args.Wrong(*id, "faces", ("point ids in 0.." + std::to_string(count - 1)).c_str());
      }
      polygons.FacetVertices.push_back(static_cast<int64_t>(id->Number));
    }
    polygons.FacetOffsets.push_back(static_cast<int64_t>(polygons.FacetVertices.size()));
  }
  std::string problem;
  auto leaf = MeshLeaf::Make(std::move(polygons), &problem);
  if (!leaf)
  {
    Fail(line, column, "polyhedron: " + problem);
  }
  return leaf;
}

std::shared_ptr<const MeshLeaf> Import(const Arguments& args, const std::string& directory,
  const double transform[12], int line, int column)
{
  const Value* file = args.Get("file", 0);
  if (!file || file->Type != Value::Kind::String)
  {
    Fail(line, column, "import: needs file = \"...\"");
  }
  const std::filesystem::path path = std::filesystem::path(directory) / file->String;
  const std::string named = "import: '" + path.string() + "'";
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".stl" && extension != ".off" && extension != ".obj" && extension != ".ply")
  {
    Fail(file->Line, file->Column,
      named + ": only closed meshes (.stl, .off, .obj, .ply) are supported");
  }
  std::error_code code;
  if (!std::filesystem::is_regular_file(path, code))
  {
    Fail(file->Line, file->Column, named + ": not found (relative to the model's folder)");
  }
  std::vector<Point3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(path.string(), points, polygons) || polygons.empty())
  {
    Fail(file->Line, file->Column, named + ": not a readable mesh");
  }
  // STL repeats each corner in every triangle: merged into one point.
  CGAL::Polygon_mesh_processing::merge_duplicate_points_in_polygon_soup(points, polygons);
  Mesh mesh;
  for (const Point3& p : points)
  {
    const Vec3 w = TransformPoint(transform, Vec3(p.x(), p.y(), p.z()));
    mesh.AddPoint(w.x, w.y, w.z);
  }
  for (const auto& polygon : polygons)
  {
    mesh.AddFacet(polygon.begin(), polygon.end());
  }
  std::string problem;
  auto leaf = MeshLeaf::Make(std::move(mesh), &problem);
  if (!leaf)
  {
    Fail(file->Line, file->Column, named + ": " + problem);
  }
  return leaf;
}

bool SolidPoints(const Scene& scene, const std::vector<OpenSCADFacets>& facets, int32_t node,
  std::vector<double>& points, std::string& error)
{
  if (UnionOfLeaves(scene, node))
  {
    VisitPostOrder(
      scene, node,
      [&](int32_t leaf) {
        Mesh m;
        Surface(scene, facets, leaf, m, error); // a leaf's tessellation cannot fail
        points.insert(points.end(), m.Points.begin(), m.Points.end());
        return true;
      },
      [](int32_t) { return true; });
    return true;
  }
  Mesh surface;
  if (!Surface(scene, facets, node, surface, error))
  {
    return false;
  }
  points.insert(points.end(), surface.Points.begin(), surface.Points.end());
  return true;
}

std::shared_ptr<const MeshLeaf> ConvexHull(const std::vector<double>& points)
{
  std::vector<Point3> input;
  input.reserve(points.size() / 3);
  for (size_t i = 0; i + 2 < points.size(); i += 3)
  {
    input.emplace_back(points[i], points[i + 1], points[i + 2]);
  }
  if (input.size() < 4)
  {
    return nullptr;
  }
  const std::vector<Point3> candidates = HullCandidates(input);
  CGAL::Surface_mesh<Point3> hull;
  CGAL::convex_hull_3(candidates.begin(), candidates.end(), hull);
  // CGAL numbers the hull by memory addresses and splits faces into triangles as it goes: the
  // faces joined back (exact coplanarity), corners sorted, each face triangulated again from its
  // first corner (a constrained Delaunay triangulation: no slivers), triangles sorted, so that
  // the booleans taking it further see one input every run. Triangles, not faces: snapped to the
  // exact kernel's grid, a face's corners would leave its plane.
  std::vector<CGAL::Surface_mesh<Point3>::Edge_index> edges(
    hull.edges().begin(), hull.edges().end());
  for (const auto e : edges)
  {
    const auto h = hull.halfedge(e), o = hull.opposite(h);
    if (CGAL::coplanar(hull.point(hull.source(h)), hull.point(hull.target(h)),
          hull.point(hull.target(hull.next(h))), hull.point(hull.target(hull.next(o)))))
    {
      CGAL::Euler::join_face(h, hull);
    }
  }
  std::vector<uint32_t> order;
  for (const auto v : hull.vertices())
  {
    order.push_back(v.idx());
  }
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return hull.point(CGAL::SM_Vertex_index(a)) < hull.point(CGAL::SM_Vertex_index(b));
  });
  std::vector<int64_t> id(hull.number_of_vertices() + hull.number_of_removed_vertices(), -1);
  Mesh polygons;
  for (uint32_t v : order)
  {
    id[v] = polygons.GetNumberOfPoints();
    const Point3& p = hull.point(CGAL::SM_Vertex_index(v));
    polygons.AddPoint(p.x(), p.y(), p.z());
  }
  std::vector<Vec3> corners;
  for (size_t k = 0; k < polygons.Points.size(); k += 3)
  {
    corners.emplace_back(polygons.Points[k], polygons.Points[k + 1], polygons.Points[k + 2]);
  }
  std::vector<std::vector<int64_t>> facets;
  for (const auto f : hull.faces())
  {
    std::vector<int64_t> face;
    for (const auto v : hull.vertices_around_face(hull.halfedge(f)))
    {
      face.push_back(id[v.idx()]);
    }
    std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
    const std::vector<int32_t> offsets{ 0, static_cast<int32_t>(face.size()) };
    const std::vector<int32_t> loop(face.begin(), face.end());
    const Vec3 &a = corners[face[0]], normal = Cross(corners[face[1]] - a, corners[face[2]] - a);
    std::vector<int32_t> triangles;
    if (face.size() == 3 ||
      !TriangulateWinding(offsets, loop, corners.data(), normal, false, false, triangles))
    {
      triangles.clear();
      for (size_t k = 1; k + 1 < face.size(); ++k)
      {
        triangles.insert(triangles.end(), { loop[0], loop[k], loop[k + 1] });
      }
    }
    for (size_t k = 0; k < triangles.size(); k += 3)
    {
      facets.push_back({ triangles[k], triangles[k + 1], triangles[k + 2] });
      std::rotate(facets.back().begin(),
        std::min_element(facets.back().begin(), facets.back().end()), facets.back().end());
    }
  }
  std::sort(facets.begin(), facets.end());
  for (const auto& facet : facets)
  {
    polygons.FacetVertices.insert(polygons.FacetVertices.end(), facet.begin(), facet.end());
    polygons.FacetOffsets.push_back(static_cast<int64_t>(polygons.FacetVertices.size()));
  }
  return MeshLeaf::Make(std::move(polygons), nullptr);
}
}
}
