// SPDX-License-Identifier: BSD-3-Clause
// Manifold's boolean regression pairs (../shared/data/meshes/manifold-test-models, read as
// published, doubles kept): union, difference and intersection. Never a silent wrong answer:
// each result is either refused (not Ok, one message, no polygons) or closed with the volume
// of CGAL's corefinement (exact predicates and constructions) within 1e-6, where CGAL takes
// the pair (closed, not self-intersecting).
// Reports SKIPPED (CTest: SKIP_RETURN_CODE) when the data is absent. Prints how many come
// back whole, each refusal's message, and why CGAL gives no reference where it does not.
#include "csgNaryBoolean.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

struct Polygons
{
  std::vector<Kernel::Point_3> Points;
  std::vector<std::vector<std::size_t>> Faces;
};

bool ReadOBJ(const std::string& path, Polygons& out)
{
  std::vector<CGAL::Simple_cartesian<double>::Point_3> points;
  if (!CGAL::IO::read_OBJ(path, points, out.Faces) || points.empty())
  {
    return false;
  }
  for (const auto& p : points)
  {
    out.Points.emplace_back(p.x(), p.y(), p.z());
  }
  return true;
}

csg::Mesh ToMesh(const Polygons& polygons)
{
  csg::Mesh mesh;
  for (const auto& p : polygons.Points)
  {
    mesh.AddPoint(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  for (const auto& face : polygons.Faces)
  {
    const std::vector<int64_t> ids(face.begin(), face.end());
    mesh.AddFacet(ids.begin(), ids.end());
  }
  return mesh;
}

/** The mesh in CGAL, triangulated the kernel's way (bent quads from corner 0); what keeps
 * CGAL's corefinement from taking it, empty when nothing does. */
std::string ToSurfaceMesh(const Polygons& polygons, SurfaceMesh& mesh)
{
  std::vector<std::vector<std::size_t>> triangles;
  for (const auto& face : polygons.Faces)
  {
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
    {
      triangles.push_back({ face[0], face[k], face[k + 1] });
    }
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(triangles))
  {
    return "not a polygon mesh";
  }
  PMP::polygon_soup_to_polygon_mesh(polygons.Points, triangles, mesh);
  return !CGAL::is_closed(mesh)      ? "not closed"
    : PMP::does_self_intersect(mesh) ? "self-intersecting"
                                     : std::string();
}
}

int main()
{
  const char* env = std::getenv("VTKCSG_DATA");
  const std::string source = __FILE__;
  const std::string data =
    (env ? std::string(env) : source.substr(0, source.rfind('/')) + "/../../../../../shared/data") +
    "/meshes/manifold-test-models/";
  const char* pairs[][2] = { { "Cray_left", "Cray_right" },
    { "Generic_Twin_7081.1.t0_left", "Generic_Twin_7081.1.t0_right" },
    { "Generic_Twin_7863.1.t0_left", "Generic_Twin_7863.1.t0_right" },
    { "Havocglass8_left", "Havocglass8_right" }, { "hull-body", "hull-mask" },
    { "self_intersectA", "self_intersectB" }, { "Offset1", "Offset2" }, { "Offset3", "Offset4" } };
  Polygons probe;
  if (!ReadOBJ(data + pairs[0][0] + ".obj", probe))
  {
    // Reported by CTest as skipped (SKIP_RETURN_CODE), not as passed.
    std::printf("shared data not found under %s: SKIPPED\n", data.c_str());
    return CSG_TEST_SKIP_RETURN_CODE;
  }
  const char* operations[][2] = { { "0 | 1", "union" }, { "0 - 1", "difference" },
    { "0 & 1", "intersection" } };
  int whole = 0, refused = 0, compared = 0;
  for (const auto& pair : pairs)
  {
    Polygons a, b;
    CSG_CHECK(ReadOBJ(data + pair[0] + ".obj", a) && ReadOBJ(data + pair[1] + ".obj", b),
      "%s: read", pair[0]);
    SurfaceMesh ca, cb;
    const std::string whyA = ToSurfaceMesh(a, ca), whyB = ToSurfaceMesh(b, cb);
    const bool reference = whyA.empty() && whyB.empty();
    if (!reference)
    {
      std::printf("%-28s no CGAL reference: %s\n", pair[0],
        (whyA.empty() ? pair[1] + (": " + whyB) : pair[0] + (": " + whyA)).c_str());
    }
    const std::vector<csg::Mesh> inputs = { ToMesh(a), ToMesh(b) };
    for (const auto& op : operations)
    {
      double expected = NAN;
      if (reference)
      {
        SurfaceMesh x = ca, y = cb, out;
        const bool done = op[1][0] == 'u' ? PMP::corefine_and_compute_union(x, y, out)
          : op[1][0] == 'd'               ? PMP::corefine_and_compute_difference(x, y, out)
                                          : PMP::corefine_and_compute_intersection(x, y, out);
        expected = done ? CGAL::to_double(PMP::volume(out)) : NAN;
        compared += done;
      }
      csg::ParseError error;
      const auto f = csg::BooleanFunction::Parse(op[0], 2, &error);
      const csg::NaryBooleanResult r = csg::ComputeNaryBoolean(inputs, *f, {});
      if (!r.Ok)
      {
        ++refused;
        CSG_CHECK(!r.ErrorMessage.empty() && r.GetNumberOfPolygons() == 0 && r.Points.empty(),
          "%s %s: refused without a message or with polygons", pair[0], op[1]);
        std::printf("%-28s %-12s refused: %s\n", pair[0], op[1], r.ErrorMessage.c_str());
        continue;
      }
      ++whole;
      // Closed and oriented: every directed edge walked as often as its reverse (solids may
      // touch along an edge).
      CSG_CHECK(csgtest::UnbalancedEdges(r.PolygonOffsets, r.PolygonVertices) == 0,
        "%s %s: not closed", pair[0], op[1]);
      const double volume = csgtest::Volume(r.Points, r.PolygonOffsets, r.PolygonVertices);
      CSG_CHECK(std::isnan(expected) || std::fabs(volume - expected) <= 1e-6 * std::fabs(expected),
        "%s %s: volume %.12g, CGAL %.12g", pair[0], op[1], volume, expected);
      std::printf("%-28s %-12s volume %.12g (CGAL %.12g)\n", pair[0], op[1], volume, expected);
    }
  }
  std::printf("whole: %d of 24; refused: %d; %d CGAL references\n", whole, refused, compared);
  return csgtest::Finish("TestDegenerateCorpus");
}
