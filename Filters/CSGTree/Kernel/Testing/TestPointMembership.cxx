// SPDX-License-Identifier: BSD-3-Clause
// ClassifyPoints against Scene::Contains point by point (the unpruned tree walk) on the
// paper's City and Cheese and on a scene with a torus and transformed primitives; skipped
// points; the pruning (primitive tests per point far below the scene's primitives); abort.
// Against closed meshes (exact winding numbers): a convex polyhedron against the sides of
// its planes, a torus against ray parity, overlapping shells by the positive rule, an open
// mesh refused.
#include "csgPaperScenes.h"
#include "csgPointMembership.h"
#include "csgPrimitiveTessellation.h"
#include "csgTestCheck.h"
#include "csgTestRandom.h"

#include <cmath>
#include <limits>
#include <random>

namespace
{
using namespace csg;

std::vector<Vec3> RandomPoints(const Box& box, size_t count, uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::vector<Vec3> points(count);
  for (Vec3& p : points)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      p[axis] = csgtest::Uniform(rng, box.lo[axis], box.hi[axis]);
    }
  }
  return points;
}

/** Classifies on `threads` and compares every point with Scene::Contains. */
MembershipCounts Agree(
  const char* name, const Scene& scene, const std::vector<Vec3>& points, int threads)
{
  MembershipOptions options;
  options.NumberOfThreads = threads;
  std::vector<PointClass> classes;
  MembershipCounts counts;
  CSG_CHECK(ClassifyPoints(scene, points, options, classes, counts), "%s: finished", name);
  int64_t disagree = 0, inside = 0, skipped = 0;
  for (size_t i = 0; i < points.size(); ++i)
  {
    const Vec3& p = points[i];
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
    {
      skipped += 1;
      disagree += classes[i] != PointClass::Skipped;
      continue;
    }
    const bool in = scene.Contains(scene.Root, p);
    inside += in;
    disagree += classes[i] != (in ? PointClass::Inside : PointClass::Outside);
  }
  CSG_CHECK(disagree == 0, "%s on %d threads: %lld of %zu points disagree with Scene::Contains",
    name, threads, static_cast<long long>(disagree), points.size());
  CSG_CHECK(counts.Inside == inside && counts.Skipped == skipped &&
      counts.Inside + counts.Outside + counts.Skipped == static_cast<int64_t>(points.size()),
    "%s: counts %lld in %lld out %lld skipped, expected %lld in %lld skipped", name,
    static_cast<long long>(counts.Inside), static_cast<long long>(counts.Outside),
    static_cast<long long>(counts.Skipped), static_cast<long long>(inside),
    static_cast<long long>(skipped));
  std::printf("%s: %zu points, %lld inside, %lld blocks, %.2f primitive tests per point "
              "(%zu primitives)\n",
    name, points.size(), static_cast<long long>(counts.Inside),
    static_cast<long long>(counts.Blocks),
    static_cast<double>(counts.PrimitiveTests) / std::max<size_t>(1, points.size()),
    scene.Primitives.size());
  return counts;
}

Scene Mixed()
{
  Scene scene;
  const int32_t torus =
    scene.AddLeaf(scene.AddPrimitive(MakeTorus(Vec3(0, 0, 0), Vec3(0, 0.3, 1), 1, 0.3)));
  Primitive box = MakeBox(Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.5, 0.5));
  const double shear[16] = { 1, 0.4, 0, 0.2, 0, 1, 0.3, 0, 0.1, 0, 2, 0, 0, 0, 0, 1 };
  SetTransform(box, shear);
  const int32_t sheared = scene.AddLeaf(scene.AddPrimitive(box));
  const int32_t cone =
    scene.AddLeaf(scene.AddPrimitive(MakeCone(Vec3(0, 0, -1.5), Vec3(0, 0, 1.5), 0.6, 0.1)));
  const int32_t half =
    scene.AddLeaf(scene.AddPrimitive(MakeHalfspace(Vec3(0, 0, 0), Vec3(1, 1, 0))));
  const int32_t ball = scene.AddLeaf(scene.AddPrimitive(MakeSphere(Vec3(0.8, 0, 0), 0.5)));
  // ((torus | sheared) - cone) ^-like mix: ((torus | sheared) - cone) & half, then | ball - half.
  const int32_t a = scene.AddOperation(NodeType::Union, torus, sheared);
  const int32_t b = scene.AddOperation(NodeType::Difference, a, cone);
  const int32_t c = scene.AddOperation(NodeType::Intersection, b, half);
  const int32_t half2 = scene.AddLeaf(3);
  const int32_t d = scene.AddOperation(NodeType::Difference, ball, half2);
  scene.Root = scene.AddOperation(NodeType::Union, c, d);
  std::string error;
  CSG_CHECK(scene.Finalize(&error), "mixed scene: %s", error.c_str());
  return scene;
}

Mesh Tessellated(const Primitive& primitive)
{
  TessellationOptions options;
  options.Resolution = 24;
  std::vector<int32_t> faceIds;
  return TessellatePrimitive(primitive, options, Box(), faceIds);
}

Vec3 Corner(const Mesh& mesh, int64_t facet, int64_t k)
{
  const int64_t id = mesh.FacetVertices[mesh.FacetOffsets[facet] + k];
  return Vec3(mesh.Points[3 * id], mesh.Points[3 * id + 1], mesh.Points[3 * id + 2]);
}

/** Inside a convex polyhedron: below every facet's plane (far from them, as these points are). */
bool BelowAllPlanes(const Mesh& mesh, const Vec3& p)
{
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const Vec3 a = Corner(mesh, f, 0), b = Corner(mesh, f, 1), c = Corner(mesh, f, 2);
    if (Dot(Cross(b - a, c - a), p - a) > 0)
    {
      return false;
    }
  }
  return true;
}

/** Crossings of the ray from p along an irrational direction with the mesh's triangles
 * (fan-split facets), odd: inside. */
bool OddCrossings(const Mesh& mesh, const Vec3& p)
{
  const Vec3 d(0.5773, 0.6221, 0.5289);
  int crossings = 0;
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const int64_t n = mesh.FacetOffsets[f + 1] - mesh.FacetOffsets[f];
    for (int64_t k = 1; k + 1 < n; ++k)
    {
      const Vec3 a = Corner(mesh, f, 0), b = Corner(mesh, f, k), c = Corner(mesh, f, k + 1);
      // Moeller-Trumbore.
      const Vec3 e1 = b - a, e2 = c - a, h = Cross(d, e2);
      const double det = Dot(e1, h);
      const Vec3 s = p - a;
      const double u = Dot(s, h) / det;
      const Vec3 q = Cross(s, e1);
      const double v = Dot(d, q) / det, t = Dot(e2, q) / det;
      crossings += u >= 0 && v >= 0 && u + v <= 1 && t > 0;
    }
  }
  return crossings % 2 == 1;
}

/** Points away from the mesh's surface (by `margin` from a second, reference decision). */
template <class Reference>
void AgreeMesh(const char* name, const Mesh& mesh, const Box& box, Reference&& reference)
{
  const std::vector<Vec3> points = RandomPoints(box, 20000, 5);
  MembershipOptions options;
  std::vector<PointClass> classes;
  MembershipCounts counts;
  const std::string error = ClassifyPoints(mesh, points, options, classes, counts);
  CSG_CHECK(error.empty(), "%s: %s", name, error.c_str());
  if (!error.empty())
  {
    return;
  }
  int64_t disagree = 0, inside = 0;
  for (size_t i = 0; i < points.size(); ++i)
  {
    const bool in = reference(points[i]);
    inside += in;
    disagree += classes[i] != (in ? PointClass::Inside : PointClass::Outside);
  }
  CSG_CHECK(disagree == 0 && counts.Inside == inside, "%s: %lld of %zu points disagree", name,
    static_cast<long long>(disagree), points.size());
  std::printf(
    "%s: %lld of %zu points inside\n", name, static_cast<long long>(counts.Inside), points.size());
}
}

int main()
{
  // The City: hundreds of boxes, cylinders and cones, most points far from most of them.
  const Scene city = MakeCity(400);
  Box cityBox;
  FramingBounds(city, cityBox);
  const std::vector<Vec3> cityPoints = RandomPoints(cityBox, 200000, 1);
  for (int threads : { 1, 2 })
  {
    const MembershipCounts counts = Agree("city", city, cityPoints, threads);
    CSG_CHECK(counts.Inside > 0 && counts.Outside > 0, "city: points on both sides");
    CSG_CHECK(counts.PrimitiveTests < 0.05 * city.Primitives.size() * cityPoints.size(),
      "city: the pruning leaves %lld primitive tests for %zu points and %zu primitives",
      static_cast<long long>(counts.PrimitiveTests), cityPoints.size(), city.Primitives.size());
  }

  // Cheese: spheres' union subtracted from a block cut by a rotated box (transforms).
  const Scene cheese = MakeCheese(300);
  Box cheeseBox;
  FramingBounds(cheese, cheeseBox);
  Agree("cheese", cheese, RandomPoints(cheeseBox, 100000, 2), 2);

  // A torus (not convex: never taken as full), a sheared box, a halfspace used twice, and
  // skipped points.
  const Scene mixed = Mixed();
  std::vector<Vec3> points = RandomPoints(Box{ Vec3(-2, -2, -3), Vec3(2, 2, 3) }, 50000, 3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  points.push_back(Vec3(nan, 0, 0));
  points.push_back(Vec3(0, inf, 0));
  points.push_back(Vec3(0, 0, -inf));
  const MembershipCounts counts = Agree("mixed", mixed, points, 2);
  CSG_CHECK(counts.Skipped == 3, "mixed: %lld skipped", static_cast<long long>(counts.Skipped));

  // No points at all; every point in one place.
  Agree("empty", mixed, {}, 2);
  Agree("one place", mixed, std::vector<Vec3>(1000, Vec3(0.9, 0.1, 0.05)), 2);

  // Abort: a progress callback that refuses stops the work and reports it.
  MembershipOptions abort;
  abort.Progress = [](double) { return false; };
  std::vector<PointClass> classes;
  MembershipCounts aborted;
  const std::vector<Vec3> many = RandomPoints(cityBox, 1000, 4);
  CSG_CHECK(!ClassifyPoints(city, many, abort, classes, aborted) && classes.empty(),
    "an aborted classification returns false and no classes");
  // Closed meshes, by exact winding numbers.
  const Mesh ball = Tessellated(MakeSphere(Vec3(0.1, 0.2, 0.3), 1));
  const Box around{ Vec3(-1.5, -1.5, -1.5), Vec3(1.5, 1.5, 1.5) };
  AgreeMesh("sphere mesh", ball, around, [&](const Vec3& p) { return BelowAllPlanes(ball, p); });
  const Mesh ring = Tessellated(MakeTorus(Vec3(0, 0, 0), Vec3(0.2, 0.1, 1), 1, 0.35));
  AgreeMesh("torus mesh", ring, around, [&](const Vec3& p) { return OddCrossings(ring, p); });
  // Two overlapping shells in one input: inside either (winding 1 or 2), by the positive rule.
  Mesh twice = ball;
  const Mesh other = Tessellated(MakeSphere(Vec3(-0.4, 0, 0), 0.8));
  const int64_t offset = twice.GetNumberOfPoints();
  twice.Points.insert(twice.Points.end(), other.Points.begin(), other.Points.end());
  for (int64_t f = 0; f < other.GetNumberOfFacets(); ++f)
  {
    std::vector<int64_t> ids;
    for (int64_t k = other.FacetOffsets[f]; k < other.FacetOffsets[f + 1]; ++k)
    {
      ids.push_back(other.FacetVertices[k] + offset);
    }
    twice.AddFacet(ids.begin(), ids.end());
  }
  AgreeMesh("overlapping shells", twice, around,
    [&](const Vec3& p) { return BelowAllPlanes(ball, p) || BelowAllPlanes(other, p); });
  // An open mesh is refused with the boolean's message.
  Mesh open = ball;
  open.FacetOffsets.pop_back();
  open.FacetVertices.resize(static_cast<size_t>(open.FacetOffsets.back()));
  std::vector<PointClass> refused;
  MembershipCounts none;
  const std::string error =
    ClassifyPoints(open, { Vec3(0, 0, 0) }, MembershipOptions(), refused, none);
  CSG_CHECK(!error.empty() && refused.empty(), "an open mesh is refused (%s)", error.c_str());
  return csgtest::Finish("TestPointMembership");
}
