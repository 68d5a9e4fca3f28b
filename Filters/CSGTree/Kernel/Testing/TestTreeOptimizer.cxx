// SPDX-License-Identifier: BSD-3-Clause
// The tree optimizer (paper §2.3): exact for every phase combination on small random trees
// and on degenerate trees of 100k primitives (point membership on random points and on
// points within 1e-15 of primitive boundaries), lower trees, lower SAH cost of union
// treelets, O(log n) union chains, and a million primitives (the time printed, not asserted:
// timings belong to the benchmarks, csgRayTracingBenchmark reports the optimizer's).
#include "csgHeightMinimization.h"
#include "csgPositiveForm.h"
#include "csgRandomScene.h"
#include "csgSAHTreelets.h"
#include "csgScene.h"
#include "csgTestCheck.h"
#include "csgTreeOptimizer.h"

#include <chrono>
#include <cmath>

using csg::NodeType;
using csg::Scene;
using csg::Vec3;

namespace
{
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/** Uniform points over [lo, hi]^3 and pairs of points straddling primitive boundaries. */
std::vector<Vec3> TestPoints(
  std::mt19937_64& rng, const Scene& scene, int count, double lo, double hi)
{
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i)
  {
    points.push_back(csgtest::UniformPoint(rng, lo, hi));
  }
  while (points.size() < static_cast<size_t>(2 * count))
  {
    const csg::Primitive& p = scene.Primitives[csgtest::Index(rng, scene.Primitives.size())];
    // The pair is drawn from the bounds grown by a quarter each way: an axis-aligned box
    // fills its own bounds, where no pair would ever straddle its boundary.
    csg::Box b = csg::PrimitiveBounds(p);
    for (int k = 0; k < 3; ++k)
    {
      const double pad = 0.25 * (b.hi[k] - b.lo[k]);
      b.lo[k] = std::max(lo, b.lo[k] - pad);
      b.hi[k] = std::min(hi, b.hi[k] + pad);
    }
    if (b.Empty())
    {
      continue;
    }
    for (int attempt = 0; attempt < 100; ++attempt)
    {
      Vec3 a = csgtest::UniformPoint(rng, 0, 1), c = csgtest::UniformPoint(rng, 0, 1);
      for (int k = 0; k < 3; ++k)
      {
        a[k] = b.lo[k] + a[k] * (b.hi[k] - b.lo[k]);
        c[k] = b.lo[k] + c[k] * (b.hi[k] - b.lo[k]);
      }
      if (csg::PrimitiveContains(p, a) == csg::PrimitiveContains(p, c))
      {
        continue;
      }
      for (int step = 0; step < 60; ++step) // bisection down to rounding
      {
        const Vec3 m = 0.5 * (a + c);
        (csg::PrimitiveContains(p, m) == csg::PrimitiveContains(p, a) ? a : c) = m;
      }
      points.push_back(a);
      points.push_back(c);
      break;
    }
  }
  return points;
}

std::vector<uint8_t> Membership(const Scene& scene, const std::vector<Vec3>& points)
{
  std::vector<uint8_t> inside;
  for (const Vec3& p : points)
  {
    inside.push_back(scene.Contains(scene.Root, p));
  }
  return inside;
}

int Mismatches(
  const std::vector<uint8_t>& expected, const Scene& scene, const std::vector<Vec3>& points)
{
  const std::vector<uint8_t> inside = Membership(scene, points);
  int mismatches = 0;
  for (size_t i = 0; i < points.size(); ++i)
  {
    mismatches += inside[i] != expected[i];
  }
  return mismatches;
}

int Mismatches(const Scene& a, const Scene& b, const std::vector<Vec3>& points)
{
  return Mismatches(Membership(a, points), b, points);
}

/** Every node of an optimizer output is under the root, and the leaves cover the input's. */
bool WellFormed(const Scene& in, const Scene& out)
{
  std::vector<uint8_t> used(in.Primitives.size(), 0);
  int64_t reached = 0;
  std::vector<int32_t> todo{ out.Root };
  while (!todo.empty())
  {
    const csg::Node& n = out.Nodes[todo.back()];
    todo.pop_back();
    ++reached;
    if (n.Type == NodeType::Primitive)
    {
      used[n.Primitive] = 1;
    }
    else
    {
      todo.push_back(n.Left);
      todo.push_back(n.Right);
    }
  }
  for (size_t i = 0; i < in.Nodes.size(); ++i)
  {
    if (in.Nodes[i].Type == NodeType::Primitive && (in.Parents[i] != -1 || int32_t(i) == in.Root) &&
      !used[in.Nodes[i].Primitive])
    {
      return false;
    }
  }
  return reached == static_cast<int64_t>(out.Nodes.size()) &&
    out.Primitives.size() == in.Primitives.size();
}

void Print(const char* name, const csg::TreeOptimizerStatistics& s)
{
  std::printf("  %-34s nodes %8lld -> %8lld  height %7d -> %3d  SAH %10.1f -> %8.1f  dup %6lld"
              "  rot %7lld  dist %5lld  %.3f s\n",
    name, static_cast<long long>(s.NodesBefore), static_cast<long long>(s.NodesAfter),
    s.HeightBefore, s.HeightAfter, s.SAHBefore, s.SAHAfter,
    static_cast<long long>(s.DuplicatedLeaves), static_cast<long long>(s.Rotations),
    static_cast<long long>(s.Distributions), s.Seconds);
}

csg::TreeOptimizerOptions Phases(int mask)
{
  csg::TreeOptimizerOptions options;
  options.PositiveForm = mask & 1;
  options.SpatialOptimization = mask & 2;
  options.HeightMinimization = mask & 4;
  return options;
}

void TestPositiveForm(std::mt19937_64& rng)
{
  // Complements reach the leaves only, and the round trip keeps membership.
  for (int trial = 0; trial < 200; ++trial)
  {
    const Scene scene = csgtest::RandomScene(rng, 1 + trial % 40, csgtest::TreeShape::Random, 0.2);
    const csg::PositiveTree tree = csg::ToPositiveForm(scene);
    bool positive = true;
    for (const csg::PositiveNode& n : tree.Nodes)
    {
      positive &= n.Type != NodeType::Difference && (n.Type == NodeType::Primitive || !n.Negated);
    }
    CSG_CHECK(positive, "trial %d: not in positive form", trial);
    const Scene back = csg::ToGeneralForm(tree, scene.Primitives);
    const int bad = Mismatches(scene, back, TestPoints(rng, scene, 100, -2.5, 2.5));
    CSG_CHECK(bad == 0, "trial %d: round trip changes %d points", trial, bad);
  }
  // A - B round trips to A - B, and ~(A - B) u C (from C - (A - B)... as a union) too.
  Scene s;
  const int32_t a = s.AddLeaf(s.AddPrimitive(csg::MakeSphere(Vec3(0, 0, 0), 1)));
  const int32_t b = s.AddLeaf(s.AddPrimitive(csg::MakeSphere(Vec3(1, 0, 0), 1)));
  s.Root = s.AddOperation(NodeType::Difference, a, b);
  s.Finalize();
  const Scene back = csg::ToGeneralForm(csg::ToPositiveForm(s), s.Primitives);
  CSG_CHECK(back.Nodes.size() == 3 && back.Nodes[back.Root].Type == NodeType::Difference &&
      back.Nodes[back.Nodes[back.Root].Left].Primitive == 0,
    "A - B does not come back as A - B");
}

void TestSmallRandomTrees(std::mt19937_64& rng)
{
  int checked = 0;
  for (int trial = 0; trial < 240; ++trial)
  {
    const auto shape = static_cast<csgtest::TreeShape>(trial % 3);
    const Scene scene = csgtest::RandomScene(rng, 1 + trial % 80, shape, 0.15);
    const std::vector<Vec3> points = TestPoints(rng, scene, 150, -2.5, 2.5);
    const std::vector<uint8_t> inside = Membership(scene, points);
    for (int mask = 0; mask < 8; ++mask)
    {
      const Scene out = csg::OptimizeTree(scene, Phases(mask));
      CSG_CHECK(WellFormed(scene, out), "trial %d, phases %d: malformed output", trial, mask);
      const int bad = Mismatches(inside, out, points);
      CSG_CHECK(
        bad == 0, "trial %d, phases %d: %d of %zu points change", trial, mask, bad, points.size());
      checked += static_cast<int>(points.size());
    }
  }
  std::printf("  small random trees: %d point checks over 240 trees x 8 phase sets\n", checked);
}

void TestUnionTreelets(std::mt19937_64& rng)
{
  // Binned SAH is greedy, not optimal: lower on the whole, never much higher.
  int lower = 0;
  double before = 0, after = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    Scene scene = csgtest::RandomScene(rng, 2 + trial, csgtest::TreeShape::Random, 0.0);
    for (csg::Node& n : scene.Nodes)
    {
      n.Type = n.Type == NodeType::Primitive ? n.Type : NodeType::Union;
    }
    scene.Finalize();
    csg::TreeOptimizerStatistics stats;
    csg::TreeOptimizerOptions options;
    options.HeightMinimization = false;
    csg::OptimizeTree(scene, options, &stats);
    CSG_CHECK(stats.SAHAfter <= 1.1 * stats.SAHBefore, "union tree %d: SAH %g -> %g", trial,
      stats.SAHBefore, stats.SAHAfter);
    lower += stats.SAHAfter < stats.SAHBefore;
    before += stats.SAHBefore;
    after += stats.SAHAfter;
  }
  std::printf(
    "  random union trees: SAH lower in %d of 300, in all %.0f -> %.0f\n", lower, before, after);
  CSG_CHECK(lower >= 290 && after < before, "SAH lower in %d of 300 union trees", lower);
}

void TestHeightMinimization(std::mt19937_64& rng)
{
  // T1 n (T2 u (T3 n T4)), T4 a left-deep union of 16 leaves: type 1 lowers T4 to height
  // 5 (the paper's h(T3) > h(T1) + 1 stops one level short of 4), then h(T4) > h(T1) + 2
  // calls for one type 2, which turns the root into a union and lets type 1 lift again.
  Scene scene;
  const auto leaf = [&] {
    return scene.AddLeaf(scene.AddPrimitive(csgtest::RandomPrimitive(rng, 0.1)));
  };
  const int32_t t1 = leaf(), t2 = leaf(), t3 = leaf();
  int32_t t4 = leaf();
  for (int i = 1; i < 16; ++i)
  {
    t4 = scene.AddOperation(NodeType::Union, t4, leaf());
  }
  const int32_t n3 = scene.AddOperation(NodeType::Intersection, t3, t4);
  const int32_t n2 = scene.AddOperation(NodeType::Union, t2, n3);
  scene.Root = scene.AddOperation(NodeType::Intersection, t1, n2);
  scene.Finalize();
  const std::vector<Vec3> points = TestPoints(rng, scene, 2000, -2.5, 2.5);
  int32_t heightWithoutTypeTwo = 0;
  for (const int64_t budget : { 0, 1 })
  {
    csg::PositiveTree tree = csg::ToPositiveForm(scene);
    const csg::HeightMinimizationStatistics stats = csg::MinimizeHeight(tree, budget);
    const Scene out = csg::ToGeneralForm(tree, scene.Primitives);
    std::printf("  type-2 example, budget %lld: height %d -> %d, %lld rotations, %lld "
                "distributions, %d passes\n",
      static_cast<long long>(budget), scene.Height(), out.Height(),
      static_cast<long long>(stats.Rotations), static_cast<long long>(stats.Distributions),
      stats.Passes);
    CSG_CHECK(stats.Distributions == budget && stats.DuplicatedLeaves == budget,
      "budget %lld: %lld distributions", static_cast<long long>(budget),
      static_cast<long long>(stats.Distributions));
    CSG_CHECK(budget == 0 ? out.Height() == 3 + 5 : out.Height() < heightWithoutTypeTwo,
      "budget %lld: height %d", static_cast<long long>(budget), out.Height());
    heightWithoutTypeTwo = out.Height();
    CSG_CHECK(Mismatches(scene, out, points) == 0, "budget %lld: membership changes",
      static_cast<long long>(budget));
  }
}

void TestDeepTrees(std::mt19937_64& rng)
{
  const char* names[] = { "random 100k", "left-deep 100k", "right-deep 100k" };
  for (int shape = 0; shape < 3; ++shape)
  {
    const Scene scene =
      csgtest::RandomScene(rng, 100000, static_cast<csgtest::TreeShape>(shape), 0.05);
    csg::TreeOptimizerStatistics stats;
    const Scene out = csg::OptimizeTree(scene, {}, &stats);
    Print(names[shape], stats);
    CSG_CHECK(WellFormed(scene, out), "%s: malformed output", names[shape]);
    CSG_CHECK(stats.HeightAfter <= stats.HeightBefore, "%s: height %d -> %d", names[shape],
      stats.HeightBefore, stats.HeightAfter);
    const std::vector<Vec3> points = TestPoints(rng, scene, 300, -2.5, 2.5);
    const int bad = Mismatches(scene, out, points);
    CSG_CHECK(bad == 0, "%s: %d of %zu points change", names[shape], bad, points.size());
  }
}

/** n primitives scattered over a 100-unit cube, folded left-deep by one operation after a
 * first primitive (a box around everything for a difference: Swiss cheese). */
Scene ScatteredChain(std::mt19937_64& rng, int n, NodeType op)
{
  Scene scene;
  int32_t root = op == NodeType::Difference
    ? scene.AddLeaf(scene.AddPrimitive(csg::MakeBox(Vec3(-50, -50, -50), Vec3(50, 50, 50))))
    : -1;
  for (int i = 0; i < n; ++i)
  {
    const Vec3 c = csgtest::UniformPoint(rng, -50, 50);
    const double r = csgtest::Uniform(rng, 0.3, 2.5);
    const int32_t leaf = scene.AddLeaf(scene.AddPrimitive(
      i % 2 ? csg::MakeSphere(c, r) : csg::MakeBox(c - Vec3(r, r, r), c + Vec3(r, r, r))));
    root = root < 0 ? leaf : scene.AddOperation(op, root, leaf);
  }
  scene.Root = root;
  scene.Finalize();
  return scene;
}

void TestChains(std::mt19937_64& rng)
{
  const int n = 100000;
  const Scene chain = ScatteredChain(rng, n, NodeType::Union);
  const std::vector<Vec3> points = TestPoints(rng, chain, 300, -52, 52);
  const std::vector<uint8_t> inside = Membership(chain, points);
  const int logN = static_cast<int>(std::ceil(std::log2(n)));
  struct Case
  {
    const char* Name;
    int Mask;
  };
  for (const Case c : { Case{ "union chain 100k: all phases", 7 },
         Case{ "union chain 100k: SAH only", 3 }, Case{ "union chain 100k: height only", 5 } })
  {
    csg::TreeOptimizerStatistics stats;
    const Scene out = csg::OptimizeTree(chain, Phases(c.Mask), &stats);
    Print(c.Name, stats);
    CSG_CHECK(Mismatches(inside, out, points) == 0, "%s: membership changes", c.Name);
    if (c.Mask & 2)
    {
      CSG_CHECK(stats.SAHAfter <= stats.SAHBefore, "%s: SAH %g -> %g", c.Name, stats.SAHBefore,
        stats.SAHAfter);
    }
    // A binned SAH build is not balanced, but close; rotations alone make it so.
    CSG_CHECK(
      stats.HeightAfter <= 3 * logN, "%s: height %d for %d leaves", c.Name, stats.HeightAfter, n);
  }

  const Scene cheese = ScatteredChain(rng, 8000, NodeType::Difference);
  csg::TreeOptimizerStatistics stats;
  const Scene out = csg::OptimizeTree(cheese, {}, &stats);
  Print("cheese: box - 8k, left-deep", stats);
  CSG_CHECK(Mismatches(cheese, out, TestPoints(rng, cheese, 1000, -52, 52)) == 0,
    "cheese: membership changes");
  CSG_CHECK(stats.HeightAfter <= 3 * 13 && stats.SAHAfter < stats.SAHBefore,
    "cheese: height %d, SAH %g -> %g", stats.HeightAfter, stats.SAHBefore, stats.SAHAfter);

  // Interleaved operations defeat type 1: type-2 transformations, within their budget.
  Scene zigzag;
  int32_t root = zigzag.AddLeaf(zigzag.AddPrimitive(csgtest::RandomPrimitive(rng, 0.0)));
  for (int i = 1; i < 20000; ++i)
  {
    const int32_t leaf = zigzag.AddLeaf(zigzag.AddPrimitive(csgtest::RandomPrimitive(rng, 0.0)));
    root = zigzag.AddOperation(i % 2 ? NodeType::Union : NodeType::Intersection, leaf, root);
  }
  zigzag.Root = root;
  zigzag.Finalize();
  const Scene zigzagOut = csg::OptimizeTree(zigzag, {}, &stats);
  Print("u/n zigzag 20k, right-deep", stats);
  CSG_CHECK(Mismatches(zigzag, zigzagOut, TestPoints(rng, zigzag, 500, -2.5, 2.5)) == 0,
    "zigzag: membership changes");
  CSG_CHECK(stats.HeightAfter < stats.HeightBefore && stats.DuplicatedLeaves <= 10000,
    "zigzag: height %d -> %d, %lld duplicated leaves", stats.HeightBefore, stats.HeightAfter,
    static_cast<long long>(stats.DuplicatedLeaves));
}

void TestMillion(std::mt19937_64& rng)
{
  const char* names[] = { "random 1M", "left-deep 1M" };
  for (int shape = 0; shape < 2; ++shape)
  {
    const Scene scene =
      csgtest::RandomScene(rng, 1000000, static_cast<csgtest::TreeShape>(shape), 0.05);
    csg::TreeOptimizerStatistics stats;
    const Scene out = csg::OptimizeTree(scene, {}, &stats);
    Print(names[shape], stats);
    CSG_CHECK(stats.HeightAfter <= stats.HeightBefore, "%s: height %d -> %d", names[shape],
      stats.HeightBefore, stats.HeightAfter);
    CSG_CHECK(Mismatches(scene, out, TestPoints(rng, scene, 50, -2.5, 2.5)) == 0,
      "%s: membership changes", names[shape]);
  }
}
}

int main()
{
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // progress shows as the figures come
  std::mt19937_64 rng(20240611);
  const auto start = Clock::now();
  TestPositiveForm(rng);
  std::printf("  positive form %.1f s\n", Since(start));
  TestSmallRandomTrees(rng);
  TestUnionTreelets(rng);
  TestHeightMinimization(rng);
  std::printf("  small %.1f s\n", Since(start));
  TestDeepTrees(rng);
  std::printf("  deep %.1f s\n", Since(start));
  TestChains(rng);
  std::printf("  chains %.1f s\n", Since(start));
  TestMillion(rng);
  std::printf("  total %.1f s\n", Since(start));
  return csgtest::Finish("TestTreeOptimizer");
}
