// SPDX-License-Identifier: BSD-3-Clause
// Scan to solid, the CGAL stage: a reconstructed triangle soup made one closed, outward,
// non-self-intersecting shell, the input the exact boolean takes, or a clear refusal.
#include "csgPoissonSurface.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <unordered_map>

namespace csg
{
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

std::string CleanToSolid(const Mesh& soup, Mesh& solid, PoissonSurfaceStatistics& statistics)
{
  std::vector<Kernel::Point_3> points;
  for (int64_t i = 0; i < soup.GetNumberOfPoints(); ++i)
  {
    points.emplace_back(soup.Points[3 * i], soup.Points[3 * i + 1], soup.Points[3 * i + 2]);
  }
  std::vector<std::vector<size_t>> polygons;
  for (int64_t f = 0; f < soup.GetNumberOfFacets(); ++f)
  {
    polygons.emplace_back(soup.FacetVertices.begin() + soup.FacetOffsets[f],
      soup.FacetVertices.begin() + soup.FacetOffsets[f + 1]);
  }
  const int64_t reconstructed = static_cast<int64_t>(polygons.size());
  // Coincident points merged, polygons with a repeated vertex or twice over dropped; then one
  // orientation for each piece, points split where a piece would not be a manifold.
  PMP::repair_polygon_soup(points, polygons);
  PMP::orient_polygon_soup(points, polygons);
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (mesh.number_of_faces() == 0)
  {
    return "the reconstruction has no surface";
  }
  statistics.RemovedComponents =
    static_cast<int64_t>(PMP::keep_largest_connected_components(mesh, 1));
  // Triangles of no area (collinear or coincident corners) are collapsed into their
  // neighbours: a self-intersection test counts them as intersecting.
  PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  statistics.RemovedTriangles = reconstructed - static_cast<int64_t>(mesh.number_of_faces());
  // A level set of the indicator function has no boundary, but PCL's extraction drops the
  // triangles of a cell where it finds no edge pair ("Vertex pair not in list"), a few small
  // holes on a large model: each is closed by CGAL's minimal-area triangulation of its loop.
  std::vector<SurfaceMesh::Halfedge_index> holes;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(holes));
  for (auto hole : holes)
  {
    std::vector<SurfaceMesh::Face_index> patch;
    PMP::triangulate_hole(mesh, hole, std::back_inserter(patch));
  }
  statistics.FilledHoles = static_cast<int64_t>(holes.size());
  if (!CGAL::is_closed(mesh))
  {
    size_t border = 0;
    for (auto h : mesh.halfedges())
    {
      border += mesh.is_border(h) ? 1 : 0;
    }
    return "the reconstructed surface is not closed (" + std::to_string(border) +
      " edges on a boundary): give points all round the object, or more of them";
  }
  if (PMP::does_self_intersect(mesh))
  {
    return "the reconstructed surface intersects itself: try another depth";
  }
  if (!PMP::is_outward_oriented(mesh))
  {
    PMP::reverse_face_orientations(mesh);
  }

  solid = Mesh();
  std::unordered_map<SurfaceMesh::Vertex_index, int64_t> ids;
  for (auto v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    ids[v] = solid.AddPoint(p.x(), p.y(), p.z());
  }
  for (auto f : mesh.faces())
  {
    std::vector<int64_t> loop;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      loop.push_back(ids[v]);
    }
    solid.AddFacet(loop.begin(), loop.end());
  }
  return std::string();
}
}
