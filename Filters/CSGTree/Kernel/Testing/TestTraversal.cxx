// SPDX-License-Identifier: BSD-3-Clause
// The single-hit traversal (csgTraversal) against an independent brute-force tracer: all
// primitive interval boundaries along the ray, each classified by the root's point
// membership just before and after it; the first change is the hit. Random scenes of every
// primitive type, random affine transforms, random / left-deep / right-deep trees, rays
// from outside and from inside. Away from degenerate rays (another boundary within 1e-7
// of the hit) the primitive id, face id and entering state must be identical and t agree
// to 1e-6 relative. Also: balanced stacks, the corrected Table 1 cells on hand-made
// scenes, and traversal of very deep trees.
#include "csgRandomScene.h"
#include "csgTestCheck.h"
#include "csgTraversal.h"

#include <algorithm>
#include <chrono>
#include <cmath>

using csg::NodeType;
using csg::Ray;
using csg::Scene;
using csg::Vec3;

namespace
{
struct Boundary
{
  double T;
  int32_t Primitive, Face;
};

struct Expected
{
  bool Degenerate = false; // the hit (or an earlier change) is too close to another boundary
  bool Hit = false;
  Boundary At{};
  bool Entering = false;
};

Vec3 PointAt(const Ray& r, double t)
{
  return r.Origin + t * r.Direction;
}

/** The brute-force tracer: no tables, no stacks, only membership of the root. */
Expected BruteForce(const Scene& s, const Ray& ray)
{
  std::vector<Boundary> boundaries;
  for (const csg::Node& node : s.Nodes)
  {
    if (node.Type != NodeType::Primitive)
    {
      continue;
    }
    csg::Interval intervals[csg::MaxPrimitiveIntervals];
    const int n = csg::IntersectPrimitive(s.Primitives[node.Primitive], ray, intervals);
    for (int i = 0; i < n; ++i)
    {
      for (const csg::Crossing& c : { intervals[i].Entry, intervals[i].Exit })
      {
        if (std::isfinite(c.T) && c.T > 0)
        {
          boundaries.push_back({ c.T, node.Primitive, c.Face });
        }
      }
    }
  }
  std::sort(boundaries.begin(), boundaries.end(),
    [](const Boundary& a, const Boundary& b) { return a.T < b.T; });
  Expected e;
  double previous = 0;
  bool inside = s.Contains(s.Root, PointAt(ray, 0.5 * (boundaries.empty() ? 1 : boundaries[0].T)));
  for (size_t i = 0; i < boundaries.size(); ++i)
  {
    const double t = boundaries[i].T;
    const double next = i + 1 < boundaries.size() ? boundaries[i + 1].T : t + std::max(1.0, t);
    const double gap = 1e-7 * std::max(1.0, t);
    if (t - previous < gap || next - t < gap)
    {
      e.Degenerate = true;
      return e;
    }
    const bool after = s.Contains(s.Root, PointAt(ray, 0.5 * (t + next)));
    if (after != inside)
    {
      e.Hit = true;
      e.At = boundaries[i];
      e.Entering = after;
      return e;
    }
    previous = t;
  }
  return e;
}

struct Tally
{
  int Rays = 0, Degenerate = 0, Hits = 0, Exits = 0, Misses = 0, Failures = 0;
  int64_t Steps = 0;
};

void Compare(const Scene& s, const Ray& ray, csg::TraversalStacks& stacks, Tally& tally)
{
  ++tally.Rays;
  const Expected e = BruteForce(s, ray);
  if (e.Degenerate)
  {
    ++tally.Degenerate;
    return;
  }
  const csg::TraversalResult r = csg::Traverse(s, ray, 0, stacks);
  tally.Steps += r.Steps;
  CSG_CHECK(stacks.Actions.empty() && stacks.Primitives.empty() && stacks.Times.empty(),
    "stacks not balanced: %zu %zu %zu", stacks.Actions.size(), stacks.Primitives.size(),
    stacks.Times.size());
  const csg::Hit& h = r.Nearest;
  bool ok;
  if (!e.Hit)
  {
    ++tally.Misses;
    ok = h.State == csg::HitState::Miss && h.Primitive == -1;
  }
  else
  {
    ++(e.Entering ? tally.Hits : tally.Exits);
    ok = h.Primitive == e.At.Primitive && h.Face == e.At.Face &&
      std::fabs(h.T - e.At.T) <= 1e-6 * std::fabs(e.At.T) &&
      h.State == (e.Entering ? csg::HitState::Enter : csg::HitState::Exit) &&
      std::fabs(csg::Norm(h.Normal) - 1) < 1e-9 &&
      (csg::Dot(h.Normal, ray.Direction) < 0) == e.Entering;
  }
  if (!ok)
  {
    ++tally.Failures;
    if (tally.Failures <= 10)
    {
      std::printf("mismatch: expected %s prim %d face %d t %.17g; traversal prim %d face %d t "
                  "%.17g state %d\n",
        e.Hit ? "hit" : "miss", e.At.Primitive, e.At.Face, e.At.T, h.Primitive, h.Face, h.T,
        static_cast<int>(h.State));
    }
  }
}

Ray RandomRay(const Scene& s, std::mt19937_64& rng)
{
  // Mostly from outside towards the scene; a fifth from points inside it. Aimed at a point
  // of the solid where one is found quickly, so that most rays hit.
  Ray ray;
  const bool outside = csgtest::Uniform(rng, 0, 1) < 0.8;
  ray.Origin = outside ? 4.0 * csgtest::UnitVector(rng) : csgtest::UniformPoint(rng, -1.2, 1.2);
  Vec3 target = csgtest::UniformPoint(rng, -1.2, 1.2);
  for (int attempt = 0; attempt < 20 && !s.Contains(s.Root, target); ++attempt)
  {
    target = csgtest::UniformPoint(rng, -1.2, 1.2);
  }
  ray.Direction = csgtest::Uniform(rng, 0.5, 2) * csg::Normalized(target - ray.Origin);
  return ray;
}

void TestRandomScenes(std::mt19937_64& rng)
{
  csg::TraversalStacks stacks;
  Tally tally;
  for (int trial = 0; trial < 3000; ++trial)
  {
    const auto shape = static_cast<csgtest::TreeShape>(trial % 3);
    const int n = 1 + static_cast<int>(rng() % 24);
    const Scene s = csgtest::RandomScene(rng, n, shape, trial % 4 == 0 ? 0.15 : 0.0);
    for (int k = 0; k < 100; ++k)
    {
      Compare(s, RandomRay(s, rng), stacks, tally);
    }
  }
  std::printf("random scenes: %d rays, %d degenerate skipped, %d entering hits, %d exits "
              "(origin inside), %d misses, %.1f steps per ray, %d mismatches\n",
    tally.Rays, tally.Degenerate, tally.Hits, tally.Exits, tally.Misses,
    double(tally.Steps) / std::max(1, tally.Rays - tally.Degenerate), tally.Failures);
  CSG_CHECK(tally.Failures == 0, "%d rays differ from the brute-force tracer", tally.Failures);
  CSG_CHECK(tally.Hits > 80000 && tally.Exits > 5000 && tally.Degenerate < tally.Rays / 100,
    "too few informative rays");
}

/** One ray through a hand-made scene: expected primitive and face (or -1 for a miss). */
void CheckRay(
  const Scene& s, const Ray& ray, int32_t primitive, int32_t face, double t, const char* what)
{
  csg::TraversalStacks stacks;
  const csg::Hit h = csg::Traverse(s, ray, 0, stacks).Nearest;
  CSG_CHECK(
    h.Primitive == primitive && h.Face == face && (primitive < 0 || std::fabs(h.T - t) < 1e-12),
    "%s: prim %d face %d t %.17g", what, h.Primitive, h.Face, h.T);
}

Scene Pair(const csg::Primitive& a, const csg::Primitive& b, NodeType op)
{
  Scene s;
  const int32_t left = s.AddLeaf(s.AddPrimitive(a));
  s.Root = s.AddOperation(op, left, s.AddLeaf(s.AddPrimitive(b)));
  s.Finalize();
  return s;
}

/** The cells that Table 1 corrects, each on a ray that needs it. */
void TestTableCells()
{
  const Ray x{ Vec3(-5, 0, 0), Vec3(1, 0, 0) };
  const auto box = [](double lo, double hi) {
    return csg::MakeBox(Vec3(lo, -1, -1), Vec3(hi, 1, 1));
  };
  // Union, Exit L / Exit R: from inside both, loop both until the farther exit.
  CheckRay(Pair(box(-1, 1), box(0, 2), NodeType::Union), Ray{ Vec3(0.5, 0, 0), Vec3(1, 0, 0) }, 1,
    1, 1.5, "union exit/exit");
  CheckRay(Pair(box(0, 2), box(-1, 1), NodeType::Union), Ray{ Vec3(0.5, 0, 0), Vec3(1, 0, 0) }, 0,
    1, 1.5, "union exit/exit, swapped");
  // Difference, Exit L / Enter R: leaving the subtracted box's back enters the difference,
  // and its normal flips to face the ray.
  CheckRay(Pair(box(-2, 2), box(-3, 0), NodeType::Difference), x, 1, 1, 5, "difference flips R");
  csg::TraversalStacks stacks;
  const csg::Hit h =
    csg::Traverse(Pair(box(-2, 2), box(-3, 0), NodeType::Difference), x, 0, stacks).Nearest;
  CSG_CHECK(h.Normal.x == -1 && h.State == csg::HitState::Enter, "flipped normal %g", h.Normal.x);
  // Intersection of disjoint boxes: empty bounds, a miss without looping for ever.
  CheckRay(
    Pair(box(-2, -1), box(1, 2), NodeType::Intersection), x, -1, -1, 0, "empty intersection");
  // A halfspace the ray never leaves: Exit at +inf keeps "Miss" meaning outside.
  const auto half = csg::MakeHalfspace(Vec3(0, 0, 0), Vec3(0, 1, 0)); // y < 0
  CheckRay(Pair(box(-2, 2), half, NodeType::Difference), Ray{ Vec3(-5, -0.5, 0), Vec3(1, 0, 0) },
    -1, -1, 0, "difference with a halfspace holding the ray");
  CheckRay(Pair(box(-2, 2), half, NodeType::Intersection), Ray{ Vec3(-5, -0.5, 0), Vec3(1, 0, 0) },
    0, 0, 3, "intersection with a halfspace holding the ray");
  CheckRay(Pair(half, box(-2, 2), NodeType::Union), Ray{ Vec3(-5, -0.5, 0), Vec3(1, 0, 0) }, -1, -1,
    0, "inside a union with a halfspace for ever");
}

/** 200k-level chains: stacks grow on the heap, results match the closed form. */
void TestDeepTrees()
{
  const int n = 100000;
  for (const bool leftDeep : { true, false })
  {
    Scene s;
    // A bar minus n thin slots, one per unit: the ray along the bar enters at x = 0 and
    // then sees slot i's far wall at i + 0.6 from inside each slot.
    int32_t tree = s.AddLeaf(s.AddPrimitive(csg::MakeBox(Vec3(0, -1, -1), Vec3(n, 1, 1))));
    for (int i = 0; i < n; ++i)
    {
      const int32_t slot =
        s.AddLeaf(s.AddPrimitive(csg::MakeBox(Vec3(i + 0.4, -2, -2), Vec3(i + 0.6, 2, 2))));
      tree = leftDeep ? s.AddOperation(NodeType::Difference, tree, slot)
                      : s.AddOperation(NodeType::Union, slot, tree);
    }
    s.Root = tree;
    s.Finalize();
    const auto start = std::chrono::steady_clock::now();
    csg::TraversalStacks stacks;
    const csg::TraversalResult r =
      csg::Traverse(s, Ray{ Vec3(-1, 0, 0), Vec3(1, 0, 0) }, 0, stacks);
    const csg::TraversalResult inside =
      csg::Traverse(s, Ray{ Vec3(n / 2 + 0.5, 0, 0), Vec3(1, 0, 0) }, 0, stacks);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (leftDeep)
    {
      CSG_CHECK(
        r.Nearest.Primitive == 0 && r.Nearest.Face == 0 && r.Nearest.T == 1, "left-deep entry");
      CSG_CHECK(inside.Nearest.Primitive == n / 2 + 1 && inside.Nearest.Face == 1 &&
          std::fabs(inside.Nearest.T - 0.1) < 1e-9 && inside.Nearest.State == csg::HitState::Enter,
        "left-deep: slot wall, prim %d t %g", inside.Nearest.Primitive, inside.Nearest.T);
    }
    else
    {
      CSG_CHECK(r.Nearest.Primitive == 0 && r.Nearest.T == 1, "right-deep entry");
      CSG_CHECK(inside.Nearest.Primitive == 0 && inside.Nearest.Face == 1 &&
          inside.Nearest.T == n - (n / 2 + 0.5) && inside.Nearest.State == csg::HitState::Exit,
        "right-deep: bar exit, prim %d t %g", inside.Nearest.Primitive, inside.Nearest.T);
    }
    std::printf("%s tree of %zu nodes: %d and %d steps, %.3f s\n",
      leftDeep ? "left-deep" : "right-deep", s.Nodes.size(), r.Steps, inside.Steps, seconds);
  }
}
}

int main()
{
  std::mt19937_64 rng(3);
  TestTableCells();
  TestRandomScenes(rng);
  TestDeepTrees();
  return csgtest::Finish("TestTraversal");
}
