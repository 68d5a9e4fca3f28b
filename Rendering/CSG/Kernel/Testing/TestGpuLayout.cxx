// SPDX-License-Identifier: BSD-3-Clause
// The texel layout read by the GLSL traversal: every node and primitive record holds the
// scene's values at the documented offsets (leaves carry their primitive in place of left,
// parents match, infinite bounds are clamped), the height and the stack bounds follow the
// tree, an empty scene flattens to nothing, satellites (objects, top-level BVH and
// instances) land at their documented offsets with ObjectScene::Flatten's global ids, and a
// mesh used by two leaves is laid out once: its BVH walked from the texels as the shader walks
// it reaches every triangle once, inside its nodes' boxes, with its corners and facet.
#include "csgGpuLayout.h"
#include "csgMeshLeaf.h"
#include "csgRandomScene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

namespace
{
bool Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::fprintf(stderr, "FAILED: %s\n", what.c_str());
  }
  return condition;
}

/** Whether texel b is the nearest float to bound v on its outer side (below a lower bound, above
 * an upper one), or +-GpuInfinity beyond it. */
bool Outward(float b, double v, bool up)
{
  if (std::fabs(v) >= csg::GpuInfinity)
  {
    return b == (v > 0 ? csg::GpuInfinity : -csg::GpuInfinity);
  }
  const float inner = std::nextafter(b, up ? -csg::GpuInfinity : csg::GpuInfinity);
  return up ? (static_cast<double>(b) >= v && static_cast<double>(inner) < v)
            : (static_cast<double>(b) <= v && static_cast<double>(inner) > v);
}
}

int main()
{
  bool ok = true;
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial)
  {
    const csg::Scene s = csgtest::RandomScene(rng, 1 + trial, csgtest::TreeShape::Random, 0.3);
    const csg::GpuLayout g = csg::FlattenForGpu(s);
    ok &= Check(g.Root == s.Root && g.Height == s.Height(), "root and height");
    const bool torus = std::any_of(s.Primitives.begin(), s.Primitives.end(),
      [](const csg::Primitive& p) { return p.Type == csg::PrimitiveType::Torus; });
    ok &= Check(g.HasTorus == torus, "HasTorus, which compiles the torus code in");
    ok &= Check(g.Nodes.size() == 4 * s.Nodes.size() && g.Bounds.size() == 8 * s.Nodes.size() &&
        g.Primitives.size() == 4 * csg::GpuPrimitiveTexels * s.Primitives.size(),
      "texel counts");
    for (size_t i = 0; i < s.Nodes.size(); ++i)
    {
      const csg::Node& n = s.Nodes[i];
      const int32_t* t = &g.Nodes[4 * i];
      const bool leaf = n.Type == csg::NodeType::Primitive;
      ok &= Check(t[0] == static_cast<int32_t>(n.Type) && t[1] == (leaf ? n.Primitive : n.Left) &&
          t[2] == n.Right && t[3] == s.Parents[i],
        "node texel " + std::to_string(i));
      const float* b = &g.Bounds[8 * i];
      for (int k = 0; k < 3; ++k)
      {
        ok &= Check(
          Outward(b[k], s.Bounds[i].lo[k], false) && Outward(b[4 + k], s.Bounds[i].hi[k], true),
          "bounds texels " + std::to_string(i) + ", rounded outward");
      }
    }
    for (size_t i = 0; i < s.Primitives.size(); ++i)
    {
      const csg::Primitive& p = s.Primitives[i];
      const float* t = &g.Primitives[4 * csg::GpuPrimitiveTexels * i];
      bool same = t[0] == static_cast<float>(p.Type) && t[1] == static_cast<float>(p.R0) &&
        t[2] == static_cast<float>(p.R1) && t[3] == (p.HasColor ? 1.f : 0.f);
      for (int k = 0; k < 3; ++k)
      {
        same &= t[4 + k] == static_cast<float>(p.A[k]) && t[8 + k] == static_cast<float>(p.B[k]);
      }
      for (int k = 0; k < 12; ++k)
      {
        same &= t[12 + k] == static_cast<float>(p.Inverse[k]);
      }
      for (int k = 0; k < 4; ++k)
      {
        same &= t[24 + k] == static_cast<float>(p.Color[k]);
      }
      ok &= Check(same, "primitive record " + std::to_string(i));
    }
  }
  const csg::GpuStackSizes sizes = csg::StackSizesForHeight(5);
  ok &= Check(sizes.Actions == 11 && sizes.Hits == 5 && sizes.Times == 5, "stacks for height 5");
  const csg::GpuStackSizes leaf = csg::StackSizesForHeight(0);
  ok &=
    Check(leaf.Actions == 3 && leaf.Hits == 1 && leaf.Times == 1, "a single leaf still gets slots");
  const csg::GpuLayout empty = csg::FlattenForGpu(csg::Scene());
  ok &= Check(empty.Root == -1 && empty.Nodes.empty() && empty.Primitives.empty(), "empty scene");

  // Satellites: objects one after the other, then the BVH, then the instance records, whose
  // global primitive ids are those of ObjectScene::Flatten.
  const csg::SatelliteScene sat = csg::MakeSatellites(40, 5);
  std::vector<const csg::Scene*> objects;
  size_t objectNodes = 0;
  for (const csg::Scene& object : sat.Objects)
  {
    objects.push_back(&object);
    objectNodes += object.Nodes.size();
  }
  const csg::TopLevelBVH bvh = csg::BuildTopLevelBVH(csg::InstanceBounds(objects, sat.Instances));
  const csg::GpuLayout g = csg::FlattenInstancesForGpu(objects, sat.Instances, bvh);
  const csg::Scene flat = sat.Flatten();
  ok &= Check(g.InstanceCount == 41 && g.BVHRoot == static_cast<int32_t>(objectNodes) &&
      g.InstanceFirst == g.BVHRoot + static_cast<int32_t>(bvh.Nodes.size()) &&
      g.GlobalPrimitiveCount == static_cast<int64_t>(flat.Primitives.size()) &&
      g.Nodes.size() == 4 * (objectNodes + bvh.Nodes.size() + 41) &&
      g.Bounds.size() == 8 * (objectNodes + bvh.Nodes.size()) + 4 * 3 * 41,
    "satellite layout sizes");
  for (size_t slot = 0; slot < bvh.Order.size(); ++slot)
  {
    const int32_t k = bvh.Order[slot];
    const int32_t* record = &g.Nodes[4 * (g.InstanceFirst + slot)];
    const csg::Scene& object = sat.Objects[sat.Instances[k].Object];
    // The record's object root is a root (parent -1) whose primitives start at record[1];
    // its first global id is where Flatten put the instance's first primitive.
    int64_t global = 0;
    for (int32_t j = 0; j < k; ++j)
    {
      global += static_cast<int64_t>(sat.Objects[sat.Instances[j].Object].Primitives.size());
    }
    const float* inverse = &g.Bounds[8 * g.InstanceFirst + 12 * slot];
    bool same = record[0] >= 0 && g.Nodes[4 * record[0] + 3] == -1 && record[2] == global;
    for (int e = 0; e < 12; ++e)
    {
      same &= inverse[e] == static_cast<float>(sat.Instances[k].Inverse[e]);
    }
    const float* first = &g.Primitives[4 * csg::GpuPrimitiveTexels * record[1]];
    same &= first[0] == static_cast<float>(object.Primitives[0].Type) &&
      first[1] == static_cast<float>(object.Primitives[0].R0);
    ok &= Check(same, "instance record " + std::to_string(slot));
  }

  // Mesh leaves: an octahedron under two leaves (one mesh), among analytic primitives.
  csg::Scene meshes;
  const csg::Primitive octahedron = csgtest::RandomPrimitive(rng, csg::PrimitiveType::Mesh);
  const int32_t sphere = meshes.AddLeaf(meshes.AddPrimitive(csg::MakeSphere(csg::Vec3(), 1)));
  const int32_t first = meshes.AddLeaf(meshes.AddPrimitive(octahedron));
  const int32_t second = meshes.AddLeaf(meshes.AddPrimitive(octahedron));
  meshes.Root = meshes.AddOperation(
    csg::NodeType::Union, sphere, meshes.AddOperation(csg::NodeType::Difference, first, second));
  meshes.Finalize();
  const csg::GpuLayout m = csg::FlattenForGpu(meshes);
  const csg::MeshLeaf& mesh = *octahedron.Mesh;
  const int32_t root = m.Nodes[4 * first + 2];
  ok &= Check(
    m.HasMesh && m.Nodes[4 * sphere + 2] == -1 && root >= 0 && m.Nodes[4 * second + 2] == root,
    "mesh leaves keep their BVH root, one mesh for both");
  const float* texels = m.Primitives.data();
  const int32_t nodes = static_cast<int32_t>(mesh.BVH().size());
  const int32_t cornerBase = m.Nodes[4 * root + 2] + 2 * nodes, facetBase = 4 * (root + nodes);
  std::vector<int> seen(mesh.TriangleFacets().size(), 0);
  std::vector<int32_t> stack{ root };
  while (!stack.empty())
  {
    const int32_t* node = &m.Nodes[4 * stack.back()];
    stack.pop_back();
    const float* lo = texels + 4 * node[2];
    if (node[1] == 0)
    {
      stack.insert(stack.end(), { node[0], node[0] + 1 });
      continue;
    }
    for (int32_t k = 0; k < node[1]; ++k)
    {
      // Triangle t of the mesh's BVH order: its corners after the nodes' boxes, its facet
      // in the table after the nodes.
      const int32_t corners = node[0] + 3 * k, slot = node[3] + k;
      const int32_t t = (corners - cornerBase) / 3;
      bool inside = t == slot - facetBase && t >= 0 && t < static_cast<int32_t>(seen.size());
      if (!inside)
      {
        ok &= Check(false, "a BVH leaf's triangles and facets in step");
        break;
      }
      ++seen[t];
      inside &= m.Nodes[slot] == mesh.TriangleFacets()[t];
      for (int c = 0; c < 3; ++c)
      {
        const double* point = &mesh.Polygons().Points[3 * mesh.Triangles()[3 * t + c]];
        for (int e = 0; e < 3; ++e)
        {
          const float x = texels[4 * (corners + c) + e];
          inside &= x == static_cast<float>(point[e]) && lo[e] <= x && x <= lo[4 + e];
        }
      }
      ok &= Check(inside, "a triangle's corners and facet, inside its BVH node's box");
    }
  }
  ok &= Check(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }),
    "the BVH reaches every triangle once");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
