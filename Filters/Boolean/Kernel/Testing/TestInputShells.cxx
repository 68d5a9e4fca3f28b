// SPDX-License-Identifier: BSD-3-Clause
// The positive winding rule on an input's shells: nested shells of one orientation, cavities,
// inside-out shells in the open, against analytic volumes; inputs that cross themselves
// refused, exactly where CGAL finds a self-intersection (noisy spheres, pushed-in corners), and
// not where only the snap makes them cross (faces a fraction of a grid step apart).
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
csg::Mesh PushedCorner()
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
  return m;
}

void TestPushedCorner()
{
  const csg::Mesh m = PushedCorner();
  CSG_CHECK(SelfIntersects(m), "the pushed-in box does not cross itself for CGAL");
  ExpectRefused("pushed corner", { m }, "crosses itself");
}

/**
 * Two boxes of one input turned by a rational rotation, facing each other across a gap of a
 * fraction of a grid step: apart on their own coordinates (for CGAL too), the snap may make
 * the facing faces cross. Such crossings are the snap's, counted and not refused, and the
 * result is the two boxes within what the snap moves (half a step per corner).
 */
void TestSnapCrossings()
{
  const double rotation[3][3] = { { 0.36, 0.48, -0.8 }, { -0.8, 0.6, 0 }, { 0.48, 0.64, 0.6 } };
  auto turned = [&](csg::Mesh m) {
    for (size_t p = 0; p < m.Points.size(); p += 3)
    {
      const double x = m.Points[p], y = m.Points[p + 1], z = m.Points[p + 2];
      for (int r = 0; r < 3; ++r)
      {
        m.Points[p + r] = rotation[r][0] * x + rotation[r][1] * y + rotation[r][2] * z;
      }
    }
    return m;
  };
  int64_t snapCrossings = 0;
  for (double gap : { 1e-14, 3e-14, 1e-13, 2e-13 })
  {
    // B's facing face inside A's, so that their corners do not snap together.
    const double a[2][3] = { { 0, 0, 0 }, { 1, 1, 1 } },
                 b[2][3] = { { 1 + gap, 0.25, 0.25 }, { 2, 0.75, 0.75 } };
    const csg::Mesh m =
      Together({ turned(csg::MakeBox(a[0], a[1])), turned(csg::MakeBox(b[0], b[1])) });
    const std::string name = "boxes " + std::to_string(gap) + " apart";
    CSG_CHECK(!SelfIntersects(m), "%s cross for CGAL", name.c_str());
    const csg::NaryBooleanResult r = Run({ m }, "0");
    CSG_CHECK(r.Ok, "%s: refused: %s", name.c_str(), r.ErrorMessage.c_str());
    if (!r.Ok)
    {
      continue;
    }
    const double v = csgtest::Volume(r.Points, r.PolygonOffsets, r.PolygonVertices);
    const double expected = 1 + 0.25 * (1 - gap);
    CSG_CHECK(std::fabs(v - expected) <= 1e-11, "%s: volume %.17g, expected %.17g", name.c_str(), v,
      expected);
    snapCrossings += r.Statistics.SnapCrossings;
  }
  // The snap made some of them cross, or the case says nothing.
  CSG_CHECK(snapCrossings > 0, "no snap crossing met");
}

/**
 * A result read back: T1's union of 50 tori has slivers within a grid step of each other,
 * which the next boolean's snap makes cross. Booleans with a box through it obey
 * V(A | B) + V(A & B) = V(A) + V(B) and V(A - B) = V(A) - V(A & B).
 */
void TestResultReadBack()
{
  const csg::PaperCase t1 = csg::MakePaperCase("t1");
  csg::ParseError error;
  const auto f = csg::BooleanFunction::Parse(t1.Expression, 50, &error);
  const csg::NaryBooleanResult first = csg::ComputeNaryBoolean(t1.Inputs, *f, {});
  CSG_CHECK(first.Ok, "t1: %s", first.ErrorMessage.c_str());
  csg::Mesh a;
  a.Points = first.Points;
  a.FacetOffsets = first.PolygonOffsets;
  a.FacetVertices = first.PolygonVertices;
  const double lo[3] = { -0.3, -0.3, -0.3 }, hi[3] = { 0.6, 0.6, 0.6 };
  const csg::Mesh b = csg::MakeBox(lo, hi);
  double volume[3] = { 0, 0, 0 };
  const char* expressions[3] = { "0 | 1", "0 & 1", "0 - 1" };
  int64_t snapCrossings = 0;
  for (int k = 0; k < 3; ++k)
  {
    const csg::NaryBooleanResult r = Run({ a, b }, expressions[k]);
    CSG_CHECK(r.Ok, "t1 read back, %s: %s", expressions[k], r.ErrorMessage.c_str());
    volume[k] = r.Ok ? csgtest::Volume(r.Points, r.PolygonOffsets, r.PolygonVertices) : NAN;
    snapCrossings = std::max(snapCrossings, r.Statistics.SnapCrossings);
  }
  const double va = csgtest::Volume(a.Points, a.FacetOffsets, a.FacetVertices),
               vb = 0.9 * 0.9 * 0.9;
  CSG_CHECK(std::fabs(volume[0] + volume[1] - va - vb) <= 1e-12 * (va + vb),
    "t1 read back: |A | B| + |A & B| = %.17g, |A| + |B| = %.17g", volume[0] + volume[1], va + vb);
  CSG_CHECK(std::fabs(volume[2] - (va - volume[1])) <= 1e-12 * va,
    "t1 read back: |A - B| = %.17g, |A| - |A & B| = %.17g", volume[2], va - volume[1]);
  CSG_CHECK(volume[1] > 0.01 && volume[1] < va - 0.01, "t1 read back: the box misses it");
  CSG_CHECK(snapCrossings > 0, "t1 read back: no snap crossing met");
}
}

csg::Mesh Slab(double lo, double hi, double zLo, double zHi)
{
  const double min[3] = { lo, lo, zLo }, max[3] = { hi, hi, zHi };
  return csg::MakeBox(min, max);
}

/** Shells of one input that cross each other (a model exported as overlapping bodies): each
 * an input of its own, the input's winding their sum, positive inside. */
void TestCrossingShells()
{
  // A = [0, 2]^3 and B = [1, 3]^3 in one input: A | B, 15. C, a slab z in [1.5, 2.5] over
  // [0, 3]^2 (9), meets A in 2, B in 4, both in 0.5: (A | B) & C = 5.5.
  const csg::Mesh crossing = Together({ Box(0, 2), Box(1, 3) }), slab = Slab(0, 3, 1.5, 2.5);
  ExpectVolume("crossing boxes", { crossing }, "0", 15, 0);
  ExpectVolume("crossing boxes & slab", { crossing, slab }, "0 & 1", 5.5, 0);
  ExpectVolume("crossing boxes - slab", { crossing, slab }, "0 - 1", 9.5, 0);
  ExpectVolume("crossing boxes | slab", { crossing, slab }, "0 | 1", 18.5, 0);
  ExpectVolume("slab - crossing boxes", { slab, crossing }, "0 - 1", 3.5, 0);
  // An inside-out box through the outer box's face: winding 0 where they overlap, -1 outside
  // the outer one: the outer box less the overlap, 64 - 1.
  csg::Mesh pocket = Slab(1, 2, 1, 2);
  for (int64_t i = 0; i < pocket.GetNumberOfPoints(); ++i)
  {
    pocket.Points[3 * i] += pocket.Points[3 * i] + 1; // x in [3, 5]
  }
  for (int64_t f = 0; f < pocket.GetNumberOfFacets(); ++f)
  {
    std::reverse(pocket.FacetVertices.begin() + pocket.FacetOffsets[f],
      pocket.FacetVertices.begin() + pocket.FacetOffsets[f + 1]);
  }
  const csg::Mesh through = Together({ Box(0, 4), pocket });
  ExpectVolume("inside-out box through a face", { through }, "0", 63, 0);
  const csg::NaryBooleanResult r = Run({ crossing, slab }, "0 | 1");
  bool provenance = r.Ok && r.Statistics.SplitShells == 1;
  for (size_t k = 0; provenance && k < r.InputIndex.size(); ++k)
  {
    provenance = r.InputIndex[k] >= 0 && r.InputIndex[k] < 2 && r.InputCellId[k] >= 0 &&
      r.InputCellId[k] < (r.InputIndex[k] == 0 ? 12 : 6);
  }
  CSG_CHECK(provenance, "crossing boxes | slab: one shell split off, output cells of the inputs");
  // Shells crossing each other, one of them crossing itself too: refused.
  ExpectRefused("crossing shells, one crossing itself",
    { Together({ PushedCorner(), Box(0.25, 0.75) }) }, "crosses itself");
}

int main()
{
  TestNestedShells();
  TestCrossingShells();
  TestSelfCrossingsAgainstCGAL();
  TestPushedCorner();
  TestSnapCrossings();
  TestResultReadBack();
  return csgtest::Finish("TestInputShells");
}
