// SPDX-License-Identifier: BSD-3-Clause
// The exact mesh of a CSG tree: for trees of (rotated) boxes the mesh is exactly the tree's
// solid, so its volume is the same for every grouping factor, its winding number agrees with
// Scene::Contains at random points, and each facet lies on the face its ids name.
#include "csgRandomScene.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"
#include "csgTreeToMesh.h"

#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;

/** Generalized winding number of a closed triangle mesh at p (solid angles / 4 pi). */
double Winding(const csg::Mesh& m, const csg::Vec3& p)
{
  double total = 0;
  for (int64_t f = 0; f < m.GetNumberOfFacets(); ++f)
  {
    const int64_t b = m.FacetOffsets[f];
    const csg::Vec3 a = csg::Vec3(&m.Points[3 * m.FacetVertices[b]]) - p;
    for (int64_t k = b + 1; k + 1 < m.FacetOffsets[f + 1]; ++k)
    {
      const csg::Vec3 u = csg::Vec3(&m.Points[3 * m.FacetVertices[k]]) - p;
      const csg::Vec3 v = csg::Vec3(&m.Points[3 * m.FacetVertices[k + 1]]) - p;
      const double la = csg::Norm(a), lu = csg::Norm(u), lv = csg::Norm(v);
      total += 2 *
        std::atan2(csg::Dot(a, csg::Cross(u, v)),
          la * lu * lv + csg::Dot(a, u) * lv + csg::Dot(a, v) * lu + csg::Dot(u, v) * la);
    }
  }
  return total / (4 * Pi);
}

csg::TreeToMeshResult Mesh(const csg::Scene& scene, int grouping)
{
  csg::TreeToMeshOptions options;
  options.GroupingFactor = grouping;
  return csg::TreeToMesh(scene, options);
}

/** Random boxes, rotated and scaled, under a random tree. */
csg::Scene RandomBoxTree(uint64_t seed, int leaves)
{
  std::mt19937_64 rng(seed);
  csg::Scene scene;
  std::vector<int32_t> nodes;
  for (int k = 0; k < leaves; ++k)
  {
    const csg::Vec3 c = csgtest::UniformPoint(rng, -1, 1);
    const csg::Vec3 h = csgtest::UniformPoint(rng, 0.3, 0.9);
    csg::Primitive box = csg::MakeBox(c - h, c + h);
    double r[9];
    csgtest::RandomRotation(rng, r);
    const double m[16] = { r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, 0, 0, 0,
      1 };
    csg::SetTransform(box, m);
    nodes.push_back(scene.AddLeaf(scene.AddPrimitive(box)));
  }
  const csg::NodeType ops[3] = { csg::NodeType::Union, csg::NodeType::Intersection,
    csg::NodeType::Difference };
  while (nodes.size() > 1)
  {
    const size_t i = rng() % (nodes.size() - 1);
    // Unions dominate so that the result is rarely empty.
    const csg::NodeType op = rng() % 4 < 2 ? ops[0] : ops[1 + rng() % 2];
    nodes[i] = scene.AddOperation(op, nodes[i], nodes[i + 1]);
    nodes.erase(nodes.begin() + i + 1);
  }
  scene.Root = nodes.front();
  scene.Finalize();
  return scene;
}
}

int main()
{
  // Analytic: (A | B) - C of axis-aligned boxes.
  {
    csg::Scene s;
    const int32_t a = s.AddLeaf(s.AddPrimitive(csg::MakeBox({ 0, 0, 0 }, { 2, 2, 2 })));
    const int32_t b = s.AddLeaf(s.AddPrimitive(csg::MakeBox({ 1, 1, 1 }, { 3, 3, 3 })));
    const int32_t c = s.AddLeaf(s.AddPrimitive(csg::MakeBox({ 1.5, -1, 0.5 }, { 2.5, 4, 1.5 })));
    s.Root =
      s.AddOperation(csg::NodeType::Difference, s.AddOperation(csg::NodeType::Union, a, b), c);
    s.Finalize();
    // |A u B| = 15; C removes 1 x 2 x 1 from A u B's x in [1.5, 2], y in [0, 3] ... by pieces:
    // A part: x [1.5, 2] y [0, 2] z [0.5, 1.5] = 1; B part beyond A: x [2, 2.5] y [1, 3] z [1, 1.5]
    // = 0.5, plus x [1.5, 2] y [2, 3] z [1, 1.5] = 0.25.
    const double expected = 15 - 1 - 0.5 - 0.25;
    for (int g : { 2, 3, 0 })
    {
      const csg::TreeToMeshResult r = Mesh(s, g);
      CSG_CHECK(r.Ok && r.Errors == 0, "boxes G=%d: %s", g, r.ErrorMessage.c_str());
      CSG_CHECK(std::abs(csg::MeshVolume(r.Surface) - expected) < 1e-12,
        "boxes G=%d: volume %.15g, expected %.15g", g, csg::MeshVolume(r.Surface), expected);
      CSG_CHECK(
        r.Booleans == (g == 2 ? 2 : 1), "boxes G=%d: %lld booleans", g, (long long)r.Booleans);
    }
  }

  // Empty intermediate results fold away: (disjoint A & B) | C is C.
  {
    csg::Scene s;
    const int32_t a = s.AddLeaf(s.AddPrimitive(csg::MakeBox({ 0, 0, 0 }, { 1, 1, 1 })));
    const int32_t b = s.AddLeaf(s.AddPrimitive(csg::MakeBox({ 2, 0, 0 }, { 3, 1, 1 })));
    const int32_t c = s.AddLeaf(s.AddPrimitive(csg::MakeBox({ 0, 2, 0 }, { 1, 4, 1 })));
    s.Root =
      s.AddOperation(csg::NodeType::Union, s.AddOperation(csg::NodeType::Intersection, a, b), c);
    s.Finalize();
    const csg::TreeToMeshResult r = Mesh(s, 2);
    CSG_CHECK(r.Ok && std::abs(csg::MeshVolume(r.Surface) - 2) < 1e-12, "empty folding: volume %g",
      csg::MeshVolume(r.Surface));
  }

  // Random rotated box trees: G changes only the evaluation order, never the solid.
  for (uint64_t seed = 1; seed <= 6; ++seed)
  {
    const csg::Scene s = RandomBoxTree(seed, 9);
    const csg::TreeToMeshResult binary = Mesh(s, 2), grouped = Mesh(s, 4), all = Mesh(s, 0);
    CSG_CHECK(binary.Ok && grouped.Ok && all.Ok, "tree %d: meshed", int(seed));
    if (!(binary.Ok && grouped.Ok && all.Ok))
    {
      continue;
    }
    const double v = csg::MeshVolume(all.Surface);
    CSG_CHECK(std::abs(csg::MeshVolume(binary.Surface) - v) <= 1e-9 * std::max(1.0, v) &&
        std::abs(csg::MeshVolume(grouped.Surface) - v) <= 1e-9 * std::max(1.0, v),
      "tree %d: volumes %.12g (G=2) %.12g (G=4) %.12g (G=inf)", int(seed),
      csg::MeshVolume(binary.Surface), csg::MeshVolume(grouped.Surface), v);
    const csgtest::TopologyReport t = csgtest::CheckTopology(
      all.Surface.Points, all.Surface.FacetOffsets, all.Surface.FacetVertices);
    CSG_CHECK(all.Surface.GetNumberOfFacets() == 0 || t.IsClosedManifold(),
      "tree %d: closed 2-manifold", int(seed));

    // Membership at random points, away from the surface (the winding number is 0 or 1 there).
    std::mt19937_64 rng(100 + seed);
    int disagree = 0, tested = 0;
    for (int k = 0; k < 400; ++k)
    {
      const csg::Vec3 p = csgtest::UniformPoint(rng, -2, 2);
      const double w = all.Surface.GetNumberOfFacets() ? Winding(all.Surface, p) : 0.0;
      if (std::abs(w - std::round(w)) > 1e-6)
      {
        continue;
      }
      ++tested;
      disagree += (std::round(w) > 0.5) != s.Contains(s.Root, p);
    }
    CSG_CHECK(disagree == 0, "tree %d: %d of %d points disagree with Scene::Contains", int(seed),
      disagree, tested);

    // Provenance: every facet lies in the plane of the box face its ids name.
    int off = 0;
    for (int64_t f = 0; f < all.Surface.GetNumberOfFacets(); ++f)
    {
      const csg::Primitive& box = s.Primitives[all.PrimitiveId[f]];
      const int face = all.FaceId[f];
      const int axis = face / 2;
      csg::Vec3 n;
      n[axis] = face % 2 ? 1 : -1;
      const csg::Vec3 corner = face % 2 ? box.B : box.A;
      const csg::Vec3 worldNormal = csg::Normalized(csg::TransformNormal(box.Inverse, n));
      const csg::Vec3 worldCorner = csg::TransformPoint(box.Transform, corner);
      for (int64_t k = all.Surface.FacetOffsets[f]; k < all.Surface.FacetOffsets[f + 1]; ++k)
      {
        const csg::Vec3 q(&all.Surface.Points[3 * all.Surface.FacetVertices[k]]);
        off += std::abs(csg::Dot(q - worldCorner, worldNormal)) > 1e-9;
      }
    }
    CSG_CHECK(off == 0, "tree %d: %d facet corners off the face their ids name", int(seed), off);
  }

  // Curved primitives: a cylinder through a sphere, the same solid whatever G.
  {
    csg::Scene s;
    const int32_t sphere = s.AddLeaf(s.AddPrimitive(csg::MakeSphere({ 0, 0, 0 }, 1)));
    const int32_t drill =
      s.AddLeaf(s.AddPrimitive(csg::MakeCylinder({ 0.1, 0, -2 }, { 0.1, 0, 2 }, 0.4)));
    const int32_t cap =
      s.AddLeaf(s.AddPrimitive(csg::MakeCone({ 0, 0, 0.5 }, { 0, 0, 1.6 }, 0.8, 0)));
    s.Root = s.AddOperation(
      csg::NodeType::Union, s.AddOperation(csg::NodeType::Difference, sphere, drill), cap);
    s.Finalize();
    const csg::TreeToMeshResult a = Mesh(s, 2), b = Mesh(s, 0);
    CSG_CHECK(a.Ok && b.Ok && a.Errors == 0 && b.Errors == 0, "drilled sphere meshed");
    CSG_CHECK(std::abs(csg::MeshVolume(a.Surface) - csg::MeshVolume(b.Surface)) < 1e-9,
      "drilled sphere: %.12g vs %.12g", csg::MeshVolume(a.Surface), csg::MeshVolume(b.Surface));
    const csgtest::TopologyReport t =
      csgtest::CheckTopology(b.Surface.Points, b.Surface.FacetOffsets, b.Surface.FacetVertices);
    CSG_CHECK(t.IsClosedManifold(), "drilled sphere: closed 2-manifold");
  }
  // A plate drilled one hole after another (G = 2): each result, triangulated with the holes'
  // rims split by earlier diagonals, has zero-area triangles along the rims in chains; the next
  // boolean must take them back in and stay exact.
  {
    csg::Scene s;
    int32_t node = s.AddLeaf(s.AddPrimitive(csg::MakeBox({ 0, 0, 0 }, { 200, 200, 5 })));
    for (int k = 0; k < 16; ++k)
    {
      const double x = 24 + 47.5 * (k % 4), y = 24 + 47.5 * (k / 4);
      const int32_t hole =
        s.AddLeaf(s.AddPrimitive(csg::MakeCylinder({ x, y, -1 }, { x, y, 6 }, 11.4)));
      node = s.AddOperation(csg::NodeType::Difference, node, hole);
    }
    s.Root = node;
    s.Finalize();
    csg::TreeToMeshOptions options;
    options.Tessellation.Resolution = 24;
    options.GroupingFactor = 2;
    const csg::TreeToMeshResult binary = csg::TreeToMesh(s, options);
    // Each 24-gon hole removes 12 r^2 sin(15 deg) x 5.
    const double hole = 12 * 11.4 * 11.4 * std::sin(3.14159265358979323846 / 12) * 5;
    const double expected = 200.0 * 200 * 5 - 16 * hole;
    CSG_CHECK(binary.Ok && binary.Errors == 0 && binary.Booleans == 16, "plate: %s, %lld errors",
      binary.ErrorMessage.c_str(), (long long)binary.Errors);
    CSG_CHECK(std::abs(csg::MeshVolume(binary.Surface) - expected) < 1e-9 * expected,
      "plate: volume %.9f, expected %.9f", csg::MeshVolume(binary.Surface), expected);
    const csgtest::TopologyReport t = csgtest::CheckTopology(
      binary.Surface.Points, binary.Surface.FacetOffsets, binary.Surface.FacetVertices);
    CSG_CHECK(t.IsClosedManifold(), "plate: closed 2-manifold");
  }
  return csgtest::Finish("TestTreeToMesh");
}
