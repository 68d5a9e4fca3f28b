// SPDX-License-Identifier: BSD-3-Clause
// The positive winding rule on an input's shells: nested shells of one orientation, cavities,
// inside-out shells in the open, against analytic volumes; inputs that cross themselves
// refused, exactly where CGAL finds a self-intersection (noisy spheres, pushed-in corners).
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace
{
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

csg::Mesh Box(double lo, double hi, bool insideOut = false)
{
  const double min[3] = { lo, lo, lo }, max[3] = { hi, hi, hi };
  csg::Mesh box = csg::MakeBox(min, max);
  if (insideOut)
  {
    for (int64_t f = 0; f < box.GetNumberOfFacets(); ++f)
    {
      std::reverse(box.FacetVertices.begin() + box.FacetOffsets[f],
        box.FacetVertices.begin() + box.FacetOffsets[f + 1]);
    }
  }
  return box;
}

/** The shells as one input. */
csg::Mesh Together(const std::vector<csg::Mesh>& shells)
{
  csg::Mesh all;
  for (const csg::Mesh& s : shells)
  {
    const int64_t offset = all.GetNumberOfPoints();
    all.Points.insert(all.Points.end(), s.Points.begin(), s.Points.end());
    for (int64_t f = 0; f < s.GetNumberOfFacets(); ++f)
    {
      for (int64_t k = s.FacetOffsets[f]; k < s.FacetOffsets[f + 1]; ++k)
      {
        all.FacetVertices.push_back(s.FacetVertices[k] + offset);
      }
      all.FacetOffsets.push_back(static_cast<int64_t>(all.FacetVertices.size()));
    }
  }
  return all;
}

csg::NaryBooleanResult Run(const std::vector<csg::Mesh>& inputs, const char* expression)
{
  csg::ParseError error;
  auto f = csg::BooleanFunction::Parse(expression, static_cast<int>(inputs.size()), &error);
  return csg::ComputeNaryBoolean(inputs, *f, csg::NaryBooleanOptions());
}

void ExpectVolume(const char* name, const std::vector<csg::Mesh>& inputs, const char* expression,
  double volume, int64_t dropped)
{
  const csg::NaryBooleanResult r = Run(inputs, expression);
  CSG_CHECK(r.Ok, "%s: refused: %s", name, r.ErrorMessage.c_str());
  if (!r.Ok)
  {
    return;
  }
  const double v = csgtest::Volume(r.Points, r.PolygonOffsets, r.PolygonVertices);
  CSG_CHECK(
    std::fabs(v - volume) <= 1e-12 * volume, "%s: volume %.17g, expected %.17g", name, v, volume);
  CSG_CHECK(
    csgtest::CheckTopology(r.Points, r.PolygonOffsets, r.PolygonVertices).IsClosedManifold(),
    "%s: not a closed manifold", name);
  CSG_CHECK(r.Statistics.DroppedShells == dropped, "%s: %lld shells dropped, expected %lld", name,
    static_cast<long long>(r.Statistics.DroppedShells), static_cast<long long>(dropped));
}

void ExpectRefused(const char* name, const std::vector<csg::Mesh>& inputs, const char* words)
{
  const csg::NaryBooleanResult r = Run(inputs, "0");
  CSG_CHECK(!r.Ok && r.ErrorMessage.find(words) != std::string::npos,
    "%s: expected a refusal with \"%s\", got %s", name, words,
    r.Ok ? "a result" : r.ErrorMessage.c_str());
  CSG_CHECK(r.GetNumberOfPolygons() == 0, "%s: a refusal with output", name);
}

/** Does CGAL find two triangles that intersect other than at shared corners or edges? */
bool SelfIntersects(const csg::Mesh& m)
{
  std::vector<Kernel::Point_3> points;
  for (int64_t i = 0; i < m.GetNumberOfPoints(); ++i)
  {
    points.emplace_back(m.Points[3 * i], m.Points[3 * i + 1], m.Points[3 * i + 2]);
  }
  std::vector<std::array<int64_t, 3>> triangles;
  for (int64_t f = 0; f < m.GetNumberOfFacets(); ++f)
  {
    const int64_t* v = &m.FacetVertices[m.FacetOffsets[f]];
    for (int64_t k = 1; k + 1 < m.FacetOffsets[f + 1] - m.FacetOffsets[f]; ++k)
    {
      triangles.push_back({ v[0], v[k], v[k + 1] });
    }
  }
  CGAL::Surface_mesh<Kernel::Point_3> mesh;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  return PMP::does_self_intersect(mesh);
}

/** A UV sphere with each point moved at random by up to `noise` along each axis. */
csg::Mesh NoisySphere(std::mt19937_64& random, double noise)
{
  const double center[3] = { 0, 0, 0 };
  csg::Mesh sphere = csg::MakeUVSphere(center, 1, 16, 8);
  std::uniform_real_distribution<double> move(-noise, noise);
  for (double& x : sphere.Points)
  {
    x += move(random);
  }
  return sphere;
}

void TestNestedShells()
{
  const csg::Mesh other = Box(-1, 0.75);
  const double otherVolume = 1.75 * 1.75 * 1.75, overlap = 0.75 * 0.75 * 0.75;
  // Winding 2 inside the inner box: its facets bound nothing.
  ExpectVolume("nested", { Together({ Box(0, 2), Box(0.5, 1.5) }) }, "0", 8, 1);
  ExpectVolume("nested | box", { Together({ Box(0, 2), Box(0.5, 1.5) }), other }, "0 | 1",
    8 + otherVolume - overlap, 1);
  ExpectVolume(
    "nested - box", { Together({ Box(0, 2), Box(0.5, 1.5) }), other }, "0 - 1", 8 - overlap, 1);
  // A cavity: winding 0 inside the inside-out box.
  ExpectVolume("cavity", { Together({ Box(0, 2), Box(0.5, 1.5, true) }) }, "0", 7, 0);
  // An inside-out box in the open: winding -1 inside, nothing bounded.
  ExpectVolume("inside-out apart", { Together({ Box(0, 2), Box(5, 6, true) }) }, "0", 8, 1);
  // Three outward boxes, one in the other: winding 1, 2, 3; only the outer one bounds.
  ExpectVolume("three nested", { Together({ Box(0, 6), Box(1, 5), Box(2, 4) }) }, "0", 216, 2);
  // Outward, inside out, outward: winding 1, 0, 1 (a solid in a cavity).
  ExpectVolume("solid in a cavity", { Together({ Box(0, 6), Box(1, 5, true), Box(2, 4) }) }, "0",
    216 - 64 + 8, 0);
  ExpectRefused("inside out", { Box(0, 1, true) }, "bounds nothing");
  ExpectRefused("boxes crossing", { Together({ Box(0, 2), Box(1, 3) }) }, "crosses itself");
}

void TestSelfCrossingsAgainstCGAL()
{
  std::mt19937_64 random(7);
  int crossing = 0, clean = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    const csg::Mesh sphere = NoisySphere(random, trial < 20 ? 0.02 : 0.2);
    const bool expected = SelfIntersects(sphere);
    const csg::NaryBooleanResult r = Run({ sphere }, "0");
    const bool refused = !r.Ok && r.ErrorMessage.find("crosses itself") != std::string::npos;
    CSG_CHECK(refused == expected, "noisy sphere %d: CGAL %s, kernel %s", trial,
      expected ? "self-intersecting" : "clean", r.Ok ? "ok" : r.ErrorMessage.c_str());
    (expected ? crossing : clean) += 1;
  }
  std::printf("noisy spheres: %d self-intersecting, %d clean\n", crossing, clean);
  // Both kinds met, or the comparison says little.
  CSG_CHECK(crossing >= 10 && clean >= 10, "%d self-intersecting, %d clean", crossing, clean);
}

/** A box in triangles with one corner pushed through the opposite face: its facets cross
 * those of the face, some sharing a corner with them. */
void TestPushedCorner()
{
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 1, 1, 1 };
  const csg::Mesh box = csg::MakeBox(lo, hi);
  csg::Mesh m;
  m.Points = box.Points;
  for (int64_t f = 0; f < box.GetNumberOfFacets(); ++f)
  {
    const int64_t* v = &box.FacetVertices[box.FacetOffsets[f]];
    m.AddFacet({ v[0], v[1], v[2] });
    m.AddFacet({ v[0], v[2], v[3] });
  }
  for (int64_t i = 0; i < m.GetNumberOfPoints(); ++i)
  {
    if (m.Points[3 * i] == 1 && m.Points[3 * i + 1] == 1 && m.Points[3 * i + 2] == 1)
    {
      m.Points[3 * i + 2] = -0.5;
    }
  }
  CSG_CHECK(SelfIntersects(m), "the pushed-in box does not cross itself for CGAL");
  ExpectRefused("pushed corner", { m }, "crosses itself");
}
}

int main()
{
  TestNestedShells();
  TestSelfCrossingsAgainstCGAL();
  TestPushedCorner();
  return csgtest::Finish("TestInputShells");
}
