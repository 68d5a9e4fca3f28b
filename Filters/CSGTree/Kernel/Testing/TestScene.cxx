// SPDX-License-Identifier: BSD-3-Clause
// The flat CSG tree: transforms and their inverses, primitive membership, bounds that
// contain their solids (sampled), pruned membership against plain evaluation, structural
// errors of Finalize, and million-node deep trees without recursion.
#include "csgRandomScene.h"
#include "csgScene.h"
#include "csgTestCheck.h"

#include <chrono>

using csg::NodeType;
using csg::Scene;
using csg::Vec3;

namespace
{
bool InBox(const csg::Box& b, const Vec3& p)
{
  return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y && b.lo.z <= p.z &&
    p.z <= b.hi.z;
}

/** Membership without bounds, recursively: the small trees of this test only. */
bool Evaluate(const Scene& s, int32_t node, const Vec3& p)
{
  const csg::Node& n = s.Nodes[node];
  switch (n.Type)
  {
    case NodeType::Primitive:
      return csg::PrimitiveContains(s.Primitives[n.Primitive], p);
    case NodeType::Union:
      return Evaluate(s, n.Left, p) || Evaluate(s, n.Right, p);
    case NodeType::Intersection:
      return Evaluate(s, n.Left, p) && Evaluate(s, n.Right, p);
    case NodeType::Difference:
      return Evaluate(s, n.Left, p) && !Evaluate(s, n.Right, p);
  }
  return false;
}

void TestTransforms(std::mt19937_64& rng)
{
  for (int i = 0; i < 200; ++i)
  {
    csg::Primitive p = csg::MakeSphere(Vec3(), 1);
    csgtest::RandomTransform(rng, p);
    const Vec3 x = csgtest::UniformPoint(rng, -3, 3);
    const Vec3 back = csg::TransformPoint(p.Inverse, csg::TransformPoint(p.Transform, x));
    CSG_CHECK(csg::Norm(back - x) < 1e-12, "inverse off by %g", csg::Norm(back - x));
  }
  csg::Primitive p = csg::MakeSphere(Vec3(), 1);
  const double projective[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.5, 1 };
  const double singular[16] = { 1, 0, 0, 0, 2, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  CSG_CHECK(!csg::SetTransform(p, projective) && !p.HasTransform, "projective matrix accepted");
  CSG_CHECK(!csg::SetTransform(p, singular) && !p.HasTransform, "singular matrix accepted");
  const double tiny[16] = { 1e-9, 0, 0, 0, 0, 1e-9, 0, 0, 0, 0, 1e-9, 0, 0, 0, 0, 1 };
  CSG_CHECK(csg::SetTransform(p, tiny), "uniform tiny scale rejected");
}

void TestPrimitiveMembership()
{
  using csg::PrimitiveContains;
  const auto sphere = csg::MakeSphere(Vec3(1, 0, 0), 0.5);
  CSG_CHECK(
    PrimitiveContains(sphere, Vec3(1.4, 0, 0)) && !PrimitiveContains(sphere, Vec3(1.6, 0, 0)),
    "sphere");
  const auto box = csg::MakeBox(Vec3(0, 0, 0), Vec3(1, 2, 3));
  CSG_CHECK(
    PrimitiveContains(box, Vec3(0.5, 1.9, 2.9)) && !PrimitiveContains(box, Vec3(0.5, 2.1, 1)),
    "box");
  const auto cylinder = csg::MakeCylinder(Vec3(0, 0, 0), Vec3(0, 0, 2), 1);
  CSG_CHECK(PrimitiveContains(cylinder, Vec3(0.9, 0, 1.9)) &&
      !PrimitiveContains(cylinder, Vec3(0, 0, 2.1)) &&
      !PrimitiveContains(cylinder, Vec3(0.8, 0.8, 1)),
    "cylinder");
  const auto cone = csg::MakeCone(Vec3(0, 0, 0), Vec3(0, 0, 2), 1, 0);
  CSG_CHECK(
    PrimitiveContains(cone, Vec3(0.4, 0, 1)) && !PrimitiveContains(cone, Vec3(0.6, 0, 1)), "cone");
  const auto torus = csg::MakeTorus(Vec3(0, 0, 0), Vec3(0, 0, 3), 2, 0.5);
  CSG_CHECK(!PrimitiveContains(torus, Vec3(0, 0, 0)) &&
      PrimitiveContains(torus, Vec3(0, 2.4, 0.2)) && !PrimitiveContains(torus, Vec3(0, 2, 0.6)),
    "torus");
  const auto half = csg::MakeHalfspace(Vec3(0, 0, 1), Vec3(0, 0, 2));
  CSG_CHECK(PrimitiveContains(half, Vec3(5, -7, 0.9)) && !PrimitiveContains(half, Vec3(0, 0, 1.1)),
    "halfspace");

  // The transform places the object: a unit sphere scaled by 2 along x and moved to x = 10.
  auto ellipsoid = csg::MakeSphere(Vec3(), 1);
  const double m[16] = { 2, 0, 0, 10, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  csg::SetTransform(ellipsoid, m);
  CSG_CHECK(PrimitiveContains(ellipsoid, Vec3(11.9, 0, 0)) &&
      !PrimitiveContains(ellipsoid, Vec3(10, 1.1, 0)),
    "transformed sphere");
  const csg::Box b = csg::PrimitiveBounds(ellipsoid);
  CSG_CHECK(b.lo.x == 8 && b.hi.x == 12 && b.hi.y == 1, "ellipsoid bounds %g %g %g", b.lo.x, b.hi.x,
    b.hi.y);
  const csg::Box hb = csg::PrimitiveBounds(half);
  CSG_CHECK(
    hb.hi.z == 1 && std::isinf(hb.lo.z) && std::isinf(hb.hi.x), "axis-aligned halfspace bounds");
}

/** Every sampled point inside a primitive lies in its bounds, and the bounds are not loose. */
void TestPrimitiveBounds(std::mt19937_64& rng)
{
  for (const auto type :
    { csg::PrimitiveType::Sphere, csg::PrimitiveType::Box, csg::PrimitiveType::Cylinder,
      csg::PrimitiveType::Cone, csg::PrimitiveType::Torus, csg::PrimitiveType::Mesh })
  {
    for (int i = 0; i < 40; ++i)
    {
      const auto p = csgtest::RandomPrimitive(rng, type);
      const csg::Box b = csg::PrimitiveBounds(p);
      const Vec3 c = b.Center(), e = 0.5 * (b.hi - b.lo);
      csg::Box reached;
      int outside = 0;
      for (int k = 0; k < 4000; ++k)
      {
        const Vec3 u = csgtest::UniformPoint(rng, -1.3, 1.3);
        const Vec3 x(c.x + u.x * e.x, c.y + u.y * e.y, c.z + u.z * e.z);
        if (csg::PrimitiveContains(p, x))
        {
          outside += !InBox(b, x);
          reached.Add(x);
        }
      }
      CSG_CHECK(outside == 0, "%s: %d inside points out of bounds", csg::PrimitiveTypeName(p.Type),
        outside);
      // Cone and octahedron tips hold too few samples.
      const bool pointed = (p.Type == csg::PrimitiveType::Cone && (p.R0 == 0 || p.R1 == 0)) ||
        p.Type == csg::PrimitiveType::Mesh;
      if ((!p.HasTransform || p.Type == csg::PrimitiveType::Sphere) && !pointed)
      {
        // Exact bounds: samples come close to every face.
        for (int a = 0; a < 3; ++a)
        {
          CSG_CHECK(reached.lo[a] < b.lo[a] + 0.3 * e[a] && reached.hi[a] > b.hi[a] - 0.3 * e[a],
            "%s: bounds loose along %d", csg::PrimitiveTypeName(p.Type), a);
        }
      }
    }
  }
}

void TestTrees(std::mt19937_64& rng)
{
  int mismatches = 0, outOfBounds = 0, inside = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    const auto shape = static_cast<csgtest::TreeShape>(trial % 3);
    const Scene s = csgtest::RandomScene(rng, 2 + trial % 12, shape, 0.1);
    for (int k = 0; k < 200; ++k)
    {
      const Vec3 x = csgtest::UniformPoint(rng, -2, 2);
      for (int32_t node = 0; node < static_cast<int32_t>(s.Nodes.size()); ++node)
      {
        const bool in = Evaluate(s, node, x);
        mismatches += in != s.Contains(node, x);
        outOfBounds += in && !InBox(s.Bounds[node], x);
        inside += in;
      }
    }
  }
  CSG_CHECK(mismatches == 0, "%d pruned memberships differ", mismatches);
  CSG_CHECK(outOfBounds == 0, "%d inside points out of node bounds", outOfBounds);
  CSG_CHECK(inside > 10000, "only %d inside samples", inside);
}

void TestFinalizeErrors()
{
  const auto expect = [](Scene s, const char* message) {
    std::string error;
    CSG_CHECK(!s.Finalize(&error) && error.find(message) != std::string::npos,
      "expected \"%s\", got \"%s\"", message, error.c_str());
  };
  Scene base;
  base.AddPrimitive(csg::MakeSphere(Vec3(), 1));
  const int32_t a = base.AddLeaf(0), b = base.AddLeaf(0);

  Scene s = base;
  s.Root = 7;
  expect(s, "root 7 is not a node id");
  s = base;
  s.Root = s.AddOperation(NodeType::Union, a, 9);
  expect(s, "child 9 out of range");
  s = base;
  s.Nodes[b].Primitive = 3;
  s.Root = s.AddOperation(NodeType::Union, a, b);
  expect(s, "primitive 3 out of range");
  s = base;
  s.Root = s.AddOperation(NodeType::Union, a, a);
  expect(s, "node 0 is already a child of node 2");
  s = base;
  const int32_t u = s.AddOperation(NodeType::Union, a, b);
  s.Root = s.AddOperation(NodeType::Difference, u, u);
  expect(s, "is already a child");
  s = base;
  s.Root = s.AddOperation(NodeType::Union, a, b);
  s.AddOperation(NodeType::Union, s.Root, 0);
  expect(s, "node 2 is the root");
  s = base;
  // 3 and 4 are each other's child, unreachable from the root 1.
  s.Root = b;
  const int32_t c = s.AddLeaf(0);
  s.AddOperation(NodeType::Union, a, 4);
  s.AddOperation(NodeType::Intersection, 3, c);
  expect(s, "node 3 is on a cycle");
}

/** Million-node chains: Finalize, Height and Contains use explicit stacks. */
void TestDeepTrees()
{
  const int n = 500000;
  for (const bool leftDeep : { true, false })
  {
    const auto start = std::chrono::steady_clock::now();
    Scene s;
    int32_t chain = s.AddLeaf(s.AddPrimitive(csg::MakeSphere(Vec3(0, 0, 0), 0.4)));
    for (int i = 1; i < n; ++i)
    {
      const int32_t leaf = s.AddLeaf(s.AddPrimitive(csg::MakeSphere(Vec3(i, 0, 0), 0.4)));
      chain = leftDeep ? s.AddOperation(NodeType::Union, chain, leaf)
                       : s.AddOperation(NodeType::Union, leaf, chain);
    }
    s.Root = chain;
    std::string error;
    CSG_CHECK(s.Finalize(&error), "%s", error.c_str());
    CSG_CHECK(s.Height() == n - 1, "height %d", s.Height());
    CSG_CHECK(s.Contains(s.Root, Vec3(12345.2, 0, 0)) && !s.Contains(s.Root, Vec3(12345.5, 0, 0)),
      "deep membership");
    CSG_CHECK(s.Bounds[s.Root].lo.x == -0.4 && s.Bounds[s.Root].hi.x == n - 1 + 0.4, "deep bounds");
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s chain of %zu nodes: %.2f s\n", leftDeep ? "left-deep" : "right-deep",
      s.Nodes.size(), seconds);
  }
}
}

int main()
{
  std::mt19937_64 rng(3);
  TestTransforms(rng);
  TestPrimitiveMembership();
  TestPrimitiveBounds(rng);
  TestTrees(rng);
  TestFinalizeErrors();
  TestDeepTrees();
  return csgtest::Finish("TestScene");
}
