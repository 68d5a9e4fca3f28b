// SPDX-License-Identifier: BSD-3-Clause
// ComputeNaryBoolean against closed forms and boolean identities: analytic volumes (boxes,
// a box with a rotated box or prism via an independent convex clipping), closed oriented
// 2-manifold output with the expected Euler characteristic, A-A, A|A, De Morgan, xor of three,
// min-2 against the union of pairwise intersections, and thread-count invariance.
#include "csgBooleanFunction.h"
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace
{
using Point = std::array<double, 3>;
using Polygon = std::vector<Point>;

struct Run
{
  csg::NaryBooleanResult Result;
  csg::Mesh Output; // the result as a mesh, for its volume
  double Volume = 0;
  csgtest::TopologyReport Topology;
};

/** The boolean of `inputs`, checked to succeed without errors into a closed 2-manifold
 * (`manifold` false for xor, whose pieces meet along the intersection curves). */
Run Compute(const std::string& label, const std::vector<csg::Mesh>& inputs,
  const std::string& expression, int threads = 0, bool manifold = true)
{
  Run run;
  csg::ParseError error;
  const auto f = csg::BooleanFunction::Parse(expression, static_cast<int>(inputs.size()), &error);
  CSG_CHECK(f != nullptr, "%s: '%s' column %d: %s", label.c_str(), expression.c_str(), error.Column,
    error.Message.c_str());
  if (!f)
  {
    return run;
  }
  csg::NaryBooleanOptions options;
  options.NumberOfThreads = threads;
  run.Result = csg::ComputeNaryBoolean(inputs, *f, options);
  const csg::NaryBooleanResult& r = run.Result;
  CSG_CHECK(r.Ok && r.Statistics.Errors == 0, "%s: ok %d, %lld errors, %s", label.c_str(), r.Ok,
    (long long)r.Statistics.Errors, r.ErrorMessage.c_str());
  const size_t polygons = static_cast<size_t>(r.GetNumberOfPolygons());
  CSG_CHECK(r.InputIndex.size() == polygons && r.InputCellId.size() == polygons &&
      r.Flipped.size() == polygons,
    "%s: per-polygon arrays of sizes %zu %zu %zu for %zu polygons", label.c_str(),
    r.InputIndex.size(), r.InputCellId.size(), r.Flipped.size(), polygons);
  run.Output.Points = r.Points;
  run.Output.FacetOffsets = r.PolygonOffsets;
  run.Output.FacetVertices = r.PolygonVertices;
  run.Volume = csg::MeshVolume(run.Output);
  run.Topology = csgtest::CheckTopology(r.Points, r.PolygonOffsets, r.PolygonVertices);
  const csgtest::TopologyReport& t = run.Topology;
  CSG_CHECK(t.IsClosedManifold() || !manifold,
    "%s: not a closed manifold (duplicate points %lld, unused %lld, degenerate %lld, "
    "unmatched edges %lld, repeated edges %lld, pinched %lld)",
    label.c_str(), (long long)t.DuplicatePoints, (long long)t.UnusedPoints,
    (long long)t.DegenerateFacets, (long long)t.UnmatchedEdges, (long long)t.RepeatedEdges,
    (long long)t.PinchedVertices);
  return run;
}

void CheckVolume(const std::string& label, double volume, double expected, double scale)
{
  CSG_CHECK(std::abs(volume - expected) <= 1e-9 * scale, "%s: volume %.15g, expected %.15g",
    label.c_str(), volume, expected);
}

void CheckEuler(const std::string& label, const Run& run, int64_t expected)
{
  CSG_CHECK(run.Topology.EulerCharacteristic() == expected,
    "%s: Euler characteristic %lld, expected %lld", label.c_str(),
    (long long)run.Topology.EulerCharacteristic(), (long long)expected);
}

csg::Mesh Transformed(csg::Mesh mesh, double angle, Point axis, Point shift)
{
  // Rodrigues' rotation about a unit axis, then the shift.
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double& a : axis)
  {
    a /= n;
  }
  const double c = std::cos(angle), s = std::sin(angle);
  for (size_t i = 0; i < mesh.Points.size(); i += 3)
  {
    const Point p = { mesh.Points[i], mesh.Points[i + 1], mesh.Points[i + 2] };
    const double d = axis[0] * p[0] + axis[1] * p[1] + axis[2] * p[2];
    const Point k = { axis[1] * p[2] - axis[2] * p[1], axis[2] * p[0] - axis[0] * p[2],
      axis[0] * p[1] - axis[1] * p[0] };
    for (int j = 0; j < 3; ++j)
    {
      mesh.Points[i + j] = p[j] * c + k[j] * s + axis[j] * d * (1 - c) + shift[j];
    }
  }
  return mesh;
}

/** Triangle (a, b, c), counter-clockwise in xy, extruded from z0 to z1. */
csg::Mesh MakePrism(const double a[2], const double b[2], const double c[2], double z0, double z1)
{
  csg::Mesh m;
  for (const double z : { z0, z1 })
  {
    for (const double* p : { a, b, c })
    {
      m.AddPoint(p[0], p[1], z);
    }
  }
  m.AddFacet({ 0, 2, 1 });
  m.AddFacet({ 3, 4, 5 });
  for (int64_t i = 0; i < 3; ++i)
  {
    m.AddFacet({ i, (i + 1) % 3, 3 + (i + 1) % 3, 3 + i });
  }
  return m;
}

// ---- Independent reference: a convex polyhedron clipped by the half-spaces of another. ----

std::vector<Polygon> Faces(const csg::Mesh& m)
{
  std::vector<Polygon> faces;
  for (int64_t f = 0; f < m.GetNumberOfFacets(); ++f)
  {
    Polygon face;
    for (int64_t k = m.FacetOffsets[f]; k < m.FacetOffsets[f + 1]; ++k)
    {
      const double* p = m.Points.data() + 3 * m.FacetVertices[k];
      face.push_back({ p[0], p[1], p[2] });
    }
    faces.push_back(face);
  }
  return faces;
}

/** Keeps the part with n.x <= d: faces clipped (Sutherland-Hodgman), plus the cap polygon
 * through the cut points, ordered counter-clockwise around n. */
std::vector<Polygon> Clip(const std::vector<Polygon>& faces, const Point& n, double d)
{
  const auto side = [&](const Point& p) { return n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - d; };
  std::vector<Polygon> clipped;
  Polygon cap;
  for (const Polygon& face : faces)
  {
    Polygon kept;
    for (size_t i = 0; i < face.size(); ++i)
    {
      const Point &p = face[i], &q = face[(i + 1) % face.size()];
      const double sp = side(p), sq = side(q);
      if (sp <= 0)
      {
        kept.push_back(p);
      }
      if ((sp < 0) != (sq < 0))
      {
        const double t = sp / (sp - sq);
        const Point x = { p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]),
          p[2] + t * (q[2] - p[2]) };
        kept.push_back(x);
        cap.push_back(x);
      }
    }
    if (kept.size() >= 3)
    {
      clipped.push_back(kept);
    }
  }
  if (cap.size() >= 3)
  {
    Point center{ 0, 0, 0 };
    for (const Point& p : cap)
    {
      for (int j = 0; j < 3; ++j)
      {
        center[j] += p[j] / cap.size();
      }
    }
    const Point u = std::abs(n[0]) < 0.9 ? Point{ 0, -n[2], n[1] } : Point{ -n[2], 0, n[0] };
    const Point v = { n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
      n[0] * u[1] - n[1] * u[0] };
    const auto angle = [&](const Point& p) {
      const Point r = { p[0] - center[0], p[1] - center[1], p[2] - center[2] };
      return std::atan2(
        r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[0] * u[0] + r[1] * u[1] + r[2] * u[2]);
    };
    std::sort(
      cap.begin(), cap.end(), [&](const Point& a, const Point& b) { return angle(a) < angle(b); });
    clipped.push_back(cap);
  }
  return clipped;
}

double ConvexIntersectionVolume(const csg::Mesh& a, const csg::Mesh& b)
{
  std::vector<Polygon> faces = Faces(a);
  for (const Polygon& face : Faces(b))
  {
    // Newell normal of the outward counter-clockwise face.
    Point n{ 0, 0, 0 };
    for (size_t i = 0; i < face.size(); ++i)
    {
      const Point &p = face[i], &q = face[(i + 1) % face.size()];
      n[0] += (p[1] - q[1]) * (p[2] + q[2]);
      n[1] += (p[2] - q[2]) * (p[0] + q[0]);
      n[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
    faces = Clip(faces, n, n[0] * face[0][0] + n[1] * face[0][1] + n[2] * face[0][2]);
  }
  csg::Mesh soup;
  for (const Polygon& face : faces)
  {
    std::vector<int64_t> ids;
    for (const Point& p : face)
    {
      ids.push_back(soup.AddPoint(p[0], p[1], p[2]));
    }
    soup.AddFacet(ids.begin(), ids.end());
  }
  return csg::MeshVolume(soup); // the divergence theorem needs orientation, not shared points
}

// ---- Tests ----

void TestOverlappingBoxes()
{
  const double a0[3] = { 0, 0, 0 }, a1[3] = { 2, 2, 2 };
  const double b0[3] = { 1, 0.5, -1 }, b1[3] = { 3, 2.5, 1.5 };
  const std::vector<csg::Mesh> boxes = { csg::MakeBox(a0, a1), csg::MakeBox(b0, b1) };
  const double va = 8, vb = 10, vab = 1 * 1.5 * 1.5;
  const struct
  {
    const char* Expression;
    double Volume;
  } cases[] = { { "0 | 1", va + vb - vab }, { "0 & 1", vab }, { "0 - 1", va - vab },
    { "1 - 0", vb - vab }, { "0 ^ 1", va + vb - 2 * vab } };
  for (const auto& c : cases)
  {
    const bool isXor = c.Expression[2] == '^';
    const Run run = Compute(std::string("boxes ") + c.Expression, boxes, c.Expression, 0, !isXor);
    CheckVolume(std::string("boxes ") + c.Expression, run.Volume, c.Volume, va);
    if (!isXor)
    {
      CheckEuler(std::string("boxes ") + c.Expression, run, 2);
    }
  }
  // A - B: the facets of B bound the result from inside, reversed.
  const Run difference = Compute("boxes 0 - 1", boxes, "0 - 1");
  bool flippedIsB = true;
  for (size_t p = 0; p < difference.Result.Flipped.size(); ++p)
  {
    flippedIsB =
      flippedIsB && (difference.Result.Flipped[p] == 1) == (difference.Result.InputIndex[p] == 1);
  }
  CSG_CHECK(flippedIsB, "boxes 0 - 1: Flipped does not mark exactly the facets of input 1");
}

void TestConvexPairs()
{
  const double a0[3] = { 0, 0, 0 }, a1[3] = { 2, 2, 2 };
  const csg::Mesh box = csg::MakeBox(a0, a1);
  const double b0[3] = { -0.8, -0.6, -0.7 }, b1[3] = { 0.8, 0.6, 0.7 };
  const double p[3][2] = { { 0, 0 }, { 1.5, 0.2 }, { 0.4, 1.3 } };
  const struct
  {
    const char* Name;
    csg::Mesh Other;
  } others[] = {
    { "rotated box", Transformed(csg::MakeBox(b0, b1), 0.7, { 1, 2, 0.5 }, { 1.6, 1.5, 1.3 }) },
    { "prism",
      Transformed(
        MakePrism(p[0], p[1], p[2], -0.5, 1.2), 1.1, { -0.3, 1, 0.8 }, { 1.2, 1.4, 0.6 }) },
  };
  for (const auto& o : others)
  {
    const std::string label = std::string("box with ") + o.Name;
    const double va = csg::MeshVolume(box), vb = csg::MeshVolume(o.Other);
    const double vab = ConvexIntersectionVolume(box, o.Other);
    CSG_CHECK(vab > 0.05 * vb && vab < 0.95 * vb, "%s: the pair barely overlaps (%g of %g)",
      label.c_str(), vab, vb);
    CheckVolume(label + " reference", ConvexIntersectionVolume(o.Other, box), vab, va);
    const std::vector<csg::Mesh> inputs = { box, o.Other };
    const Run both = Compute(label + " &", inputs, "0 & 1");
    CheckVolume(label + " &", both.Volume, vab, va);
    CheckEuler(label + " &", both, 2);
    const Run either = Compute(label + " |", inputs, "0 | 1");
    CheckVolume(label + " |", either.Volume, va + vb - vab, va);
    CheckEuler(label + " |", either, 2);
    const Run minus = Compute(label + " -", inputs, "0 - 1");
    CheckVolume(label + " -", minus.Volume, va - vab, va);
    CheckEuler(label + " -", minus, 2);
  }
  const double prismVolume = csg::MeshVolume(MakePrism(p[0], p[1], p[2], -0.5, 1.2));
  CheckVolume("prism", prismVolume, 0.5 * (1.5 * 1.3 - 0.2 * 0.4) * 1.7, 1);
}

/** Results whose volume and topology follow from the inputs alone: containment, disjointness,
 * and a torus cut with or without breaking its ring. */
void TestAnalyticNonConvex()
{
  const double o[3] = { 0, 0, 0 }, far[3] = { 5, 0.3, -0.2 }, z[3] = { 0, 0, 1 };
  const csg::Mesh sphere = csg::MakeUVSphere(o, 1, 32, 16);
  const double vs = csg::MeshVolume(sphere);
  const double big0[3] = { -1.5, -1.4, -1.3 }, big1[3] = { 1.2, 1.3, 1.4 };
  const csg::Mesh around = csg::MakeBox(big0, big1);

  const Run inside = Compute("sphere & enclosing box", { sphere, around }, "0 & 1");
  CheckVolume("sphere & enclosing box", inside.Volume, vs, vs);
  CheckEuler("sphere & enclosing box", inside, 2);
  const Run none = Compute("sphere - enclosing box", { sphere, around }, "0 - 1");
  CSG_CHECK(none.Result.GetNumberOfPolygons() == 0, "sphere - enclosing box: %lld polygons",
    (long long)none.Result.GetNumberOfPolygons());
  const Run hollow = Compute("enclosing box - sphere", { sphere, around }, "1 - 0");
  CheckVolume("enclosing box - sphere", hollow.Volume, csg::MeshVolume(around) - vs, vs);
  CheckEuler("enclosing box - sphere", hollow, 4); // two boundary spheres

  const csg::Mesh distant = csg::MakeUVSphere(far, 0.8, 24, 12);
  const Run apart = Compute("disjoint spheres |", { sphere, distant }, "0 | 1");
  CheckVolume("disjoint spheres |", apart.Volume, vs + csg::MeshVolume(distant), vs);
  CheckEuler("disjoint spheres |", apart, 4);

  const csg::Mesh torus = csg::MakeTorus(o, z, 1, 0.3, 48, 16);
  const double vt = csg::MeshVolume(torus);
  // A box through the tube on one side: removing it breaks the ring (genus 0), keeping only it
  // leaves one piece of tube (genus 0); a box in the hole changes nothing.
  const double cut0[3] = { 0.6, -0.2, -0.5 }, cut1[3] = { 1.5, 0.25, 0.5 };
  const csg::Mesh cut = csg::MakeBox(cut0, cut1);
  CheckEuler("torus - cutting box", Compute("torus - cutting box", { torus, cut }, "0 - 1"), 2);
  CheckEuler("torus & cutting box", Compute("torus & cutting box", { torus, cut }, "0 & 1"), 2);
  const double hole0[3] = { -0.3, -0.3, -0.2 }, hole1[3] = { 0.3, 0.3, 0.2 };
  const Run ring =
    Compute("torus | box in the hole", { torus, csg::MakeBox(hole0, hole1) }, "0 | 1");
  CheckVolume("torus | box in the hole", ring.Volume, vt + 0.6 * 0.6 * 0.4, vt);
  CheckEuler("torus | box in the hole", ring, 2); // a torus and a separate box: 0 + 2
}

void TestIdentities()
{
  const double o[3] = { 0, 0, 0 }, z[3] = { 0.3, -0.2, 1 }, c[3] = { 0.7, 0.2, 0.1 };
  const double b0[3] = { -0.4, -1.2, -0.35 }, b1[3] = { 0.9, 0.45, 0.6 };
  const csg::Mesh torus = csg::MakeTorus(o, z, 1, 0.35, 40, 16);
  const csg::Mesh sphere = csg::MakeUVSphere(c, 0.7, 32, 16);
  const csg::Mesh box = csg::MakeBox(b0, b1);
  const double vt = csg::MeshVolume(torus);

  const Run empty = Compute("A - A", { torus, torus }, "0 - 1");
  CSG_CHECK(empty.Result.GetNumberOfPolygons() == 0, "A - A: %lld polygons, volume %g",
    (long long)empty.Result.GetNumberOfPolygons(), empty.Volume);
  const Run same = Compute("A | A", { torus, torus }, "0 | 1");
  CheckVolume("A | A", same.Volume, vt, vt);
  CheckEuler("A | A", same, 0);
  const Run both = Compute("A & A", { torus, torus }, "0 & 1");
  CheckVolume("A & A", both.Volume, vt, vt);

  const std::vector<csg::Mesh> ab = { torus, sphere };
  const double va = vt, vb = csg::MeshVolume(sphere);
  const Run un = Compute("A | B", ab, "0 | 1"), in = Compute("A & B", ab, "0 & 1");
  CheckVolume("inclusion-exclusion", un.Volume, va + vb - in.Volume, va);
  // De Morgan: A & B = ~(~A | ~B) and A | B = ~(~A & ~B), A - B = A & ~B.
  CheckVolume("De Morgan &", Compute("~(~A | ~B)", ab, "~(~0 | ~1)").Volume, in.Volume, va);
  CheckVolume("De Morgan |", Compute("~(~A & ~B)", ab, "~(~0 & ~1)").Volume, un.Volume, va);
  CheckVolume("A - B = A & ~B", Compute("A & ~B", ab, "0 & ~1").Volume,
    Compute("A - B", ab, "0 - 1").Volume, va);

  // xor of three: each region counted by parity = the sum of the solids, minus twice the
  // pairwise overlaps, plus four times the triple one.
  const std::vector<csg::Mesh> abc = { torus, sphere, box };
  const double vc = csg::MeshVolume(box);
  const double ab2 = in.Volume, ac = Compute("A & C", abc, "0 & 2").Volume,
               bc = Compute("B & C", abc, "1 & 2").Volume,
               abc3 = Compute("A & B & C", abc, "0 & 1 & 2").Volume;
  CSG_CHECK(abc3 > 0.05, "the three solids barely share a part (%g)", abc3);
  const double expansion = va + vb + vc - 2 * (ab2 + ac + bc) + 4 * abc3;
  for (const char* xor3 :
    { "xor(0, 1, 2)", "0 ^ 1 ^ 2", "(0 - 1 - 2) | (1 - 0 - 2) | (2 - 0 - 1) | (0 & 1 & 2)" })
  {
    CheckVolume(xor3, Compute(xor3, abc, xor3, 0, false).Volume, expansion, va);
  }
}

/** min-2 of a few T2 tori (each pair crosses twice) and the union of all their pairwise
 * intersections describe the same solid. */
void TestMinTwo()
{
  const csg::PaperCase t2 = csg::MakePaperCase("t2", 3);
  const std::vector<csg::Mesh> tori(t2.Inputs.begin(), t2.Inputs.begin() + 5);
  std::string pairs;
  for (int i = 0; i < 5; ++i)
  {
    for (int j = i + 1; j < 5; ++j)
    {
      pairs += (pairs.empty() ? "" : " | ") + std::to_string(i) + " & " + std::to_string(j);
    }
  }
  const Run min2 = Compute("min2", tori, "min2");
  const Run atleast = Compute("atleast(2, 0..4)", tori, "atleast(2, 0..4)");
  const Run expanded = Compute("pairwise union", tori, pairs);
  const double scale = csg::MeshVolume(tori[0]);
  CSG_CHECK(min2.Volume > 0, "min2 of crossing tori is empty");
  CheckVolume("min2 vs pairwise union", min2.Volume, expanded.Volume, scale);
  CheckVolume("min2 vs atleast", min2.Volume, atleast.Volume, scale);
  CheckEuler("min2 vs pairwise union", min2, expanded.Topology.EulerCharacteristic());
  double pairwise = 0;
  for (int i = 0; i < 5; ++i)
  {
    for (int j = i + 1; j < 5; ++j)
    {
      const Run pair = Compute("pair", { tori[i], tori[j] }, "0 & 1");
      CheckEuler("two tori crossing twice", pair, 4); // two separate genus-0 pieces
      pairwise += pair.Volume;
    }
  }
  // Where three tubes meet, the pairwise pieces overlap: the union is at most their sum.
  CSG_CHECK(min2.Volume <= pairwise * (1 + 1e-9),
    "min2 volume %g, sum of pairwise intersections %g", min2.Volume, pairwise);
}

/** The output as a set of triangles, each rotated to start at its smallest corner (keeping
 * its orientation): the same for any thread count. */
std::vector<std::array<double, 9>> TriangleSet(const csg::NaryBooleanResult& r)
{
  std::vector<std::array<double, 9>> triangles;
  int64_t others = 0;
  for (int64_t f = 0; f < r.GetNumberOfPolygons(); ++f)
  {
    const int64_t begin = r.PolygonOffsets[f];
    if (r.PolygonOffsets[f + 1] - begin != 3)
    {
      ++others;
      continue;
    }
    std::array<Point, 3> corners;
    for (int k = 0; k < 3; ++k)
    {
      const double* p = r.Points.data() + 3 * r.PolygonVertices[begin + k];
      corners[k] = { p[0], p[1], p[2] };
    }
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
    std::array<double, 9> t;
    for (int k = 0; k < 9; ++k)
    {
      t[k] = corners[k / 3][k % 3];
    }
    triangles.push_back(t);
  }
  CSG_CHECK(others == 0, "%lld output polygons are not triangles", (long long)others);
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

void TestThreadInvariance()
{
  for (const char* name : { "t1", "t2", "cubes30" })
  {
    const csg::PaperCase c = csg::MakePaperCase(name, 1);
    const Run one = Compute(std::string(name) + " 1 thread", c.Inputs, c.Expression, 1);
    const Run two = Compute(std::string(name) + " 2 threads", c.Inputs, c.Expression, 2);
    CSG_CHECK(one.Result.GetNumberOfPolygons() > 0, "%s: empty result", name);
    CSG_CHECK(TriangleSet(one.Result) == TriangleSet(two.Result),
      "%s: 1 and 2 threads give different triangles (%lld vs %lld)", name,
      (long long)one.Result.GetNumberOfPolygons(), (long long)two.Result.GetNumberOfPolygons());
  }
}
}

int main()
{
  TestOverlappingBoxes();
  TestConvexPairs();
  TestAnalyticNonConvex();
  TestIdentities();
  TestMinTwo();
  TestThreadInvariance();
  return csgtest::Finish("TestNaryBooleanIdentities");
}
