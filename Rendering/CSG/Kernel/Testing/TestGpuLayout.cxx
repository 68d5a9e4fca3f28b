// SPDX-License-Identifier: BSD-3-Clause
// The texel layout read by the GLSL traversal: every node and primitive record holds the
// scene's values at the documented offsets (leaves carry their primitive in place of left,
// parents match, infinite bounds are clamped), the height and the stack bounds follow the
// tree, an empty scene flattens to nothing, and satellites (objects, top-level BVH and
// instances) land at their documented offsets with ObjectScene::Flatten's global ids.
#include "csgGpuLayout.h"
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
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
