// SPDX-License-Identifier: BSD-3-Clause
#include "csgGpuLayout.h"

#include "csgMeshLeaf.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace csg
{
namespace
{
float Clamped(double v)
{
  return static_cast<float>(std::max<double>(-GpuInfinity, std::min<double>(GpuInfinity, v)));
}

void AppendTexel(std::vector<float>& out, double x, double y, double z, double w)
{
  out.insert(out.end(),
    { static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), static_cast<float>(w) });
}

/** v as the nearest float on its outer side (down for a lower bound, up for an upper one):
 * node bounds may only grow when they lose precision, or a ray through a primitive's extreme
 * point could skip it. Clamped to +-GpuInfinity as Clamped. */
float Outward(double v, bool up)
{
  const float f = Clamped(v);
  const bool inward = up ? static_cast<double>(f) < v : static_cast<double>(f) > v;
  return inward && std::fabs(f) < GpuInfinity ? std::nextafter(f, up ? GpuInfinity : -GpuInfinity)
                                              : f;
}

void AppendBox(std::vector<float>& out, const Box& b)
{
  out.insert(out.end(),
    { Outward(b.lo.x, false), Outward(b.lo.y, false), Outward(b.lo.z, false), 0.f,
      Outward(b.hi.x, true), Outward(b.hi.y, true), Outward(b.hi.z, true), 0.f });
}

/** Where a mesh leaf's BVH root goes in Nodes, and its mesh. */
using MeshSlots = std::vector<std::pair<size_t, const MeshLeaf*>>;

/** Appends scene's nodes, bounds and primitives with ids shifted past what is there; the
 * slots of its mesh leaves' BVH roots are added to meshSlots, to be filled by AppendMeshes. */
void AppendScene(GpuLayout& layout, const Scene& scene, MeshSlots& meshSlots)
{
  const int32_t nodeOffset = static_cast<int32_t>(layout.Nodes.size() / 4);
  const int32_t primitiveOffset =
    static_cast<int32_t>(layout.Primitives.size() / (4 * GpuPrimitiveTexels));
  const size_t nodeCount = scene.Nodes.size();
  layout.Nodes.reserve(layout.Nodes.size() + 4 * nodeCount);
  layout.Bounds.reserve(layout.Bounds.size() + 8 * nodeCount);
  for (size_t i = 0; i < nodeCount; ++i)
  {
    const Node& node = scene.Nodes[i];
    const bool leaf = node.Type == NodeType::Primitive;
    const int32_t parent = scene.Parents[i];
    const Primitive* p = leaf ? &scene.Primitives[node.Primitive] : nullptr;
    if (p && p->Type == PrimitiveType::Mesh)
    {
      meshSlots.emplace_back(layout.Nodes.size() + 2, p->Mesh.get());
    }
    layout.Nodes.insert(layout.Nodes.end(),
      { static_cast<int32_t>(node.Type),
        leaf ? node.Primitive + primitiveOffset : node.Left + nodeOffset,
        leaf ? -1 : node.Right + nodeOffset, parent < 0 ? -1 : parent + nodeOffset });
    AppendBox(layout.Bounds, scene.Bounds[i]);
  }

  layout.Primitives.reserve(
    layout.Primitives.size() + 4 * GpuPrimitiveTexels * scene.Primitives.size());
  for (const Primitive& p : scene.Primitives)
  {
    layout.HasTorus |= p.Type == PrimitiveType::Torus;
    AppendTexel(layout.Primitives, static_cast<double>(p.Type), p.R0, p.R1, p.HasColor ? 1 : 0);
    AppendTexel(layout.Primitives, p.A.x, p.A.y, p.A.z, 0);
    AppendTexel(layout.Primitives, p.B.x, p.B.y, p.B.z, 0);
    for (int row = 0; row < 3; ++row)
    {
      const double* m = p.Inverse + 4 * row;
      AppendTexel(layout.Primitives, m[0], m[1], m[2], m[3]);
    }
    AppendTexel(layout.Primitives, p.Color[0], p.Color[1], p.Color[2], p.Color[3]);
  }
}

/** Each mesh of meshSlots once, as csgGpuLayout.h lays them out, its BVH root in its slots. */
void AppendMeshes(GpuLayout& layout, const MeshSlots& meshSlots)
{
  std::map<const MeshLeaf*, int32_t> roots;
  std::vector<const MeshLeaf*> meshes;
  for (const auto& [slot, mesh] : meshSlots)
  {
    if (roots.emplace(mesh, 0).second)
    {
      meshes.push_back(mesh);
    }
  }
  // BVH nodes in Nodes, then the facet table; bounds and corners in Primitives.
  int32_t facetSlot = 0;
  std::vector<int32_t> facets;
  std::vector<std::pair<size_t, int32_t>> facetFixups; // a leaf's facets field, its first slot
  for (const MeshLeaf* mesh : meshes)
  {
    layout.HasMesh = true;
    const int32_t root = static_cast<int32_t>(layout.Nodes.size() / 4);
    roots[mesh] = root;
    const int32_t bounds = static_cast<int32_t>(layout.Primitives.size() / 4);
    const int32_t corners = bounds + 2 * static_cast<int32_t>(mesh->BVH().size());
    for (size_t k = 0; k < mesh->BVH().size(); ++k)
    {
      const MeshLeaf::BVHNode& node = mesh->BVH()[k];
      const int32_t box = bounds + 2 * static_cast<int32_t>(k);
      if (node.Count == 0)
      {
        layout.Nodes.insert(layout.Nodes.end(), { root + node.First, 0, box, 0 });
      }
      else
      {
        facetFixups.emplace_back(layout.Nodes.size() + 3, facetSlot + node.First);
        layout.Nodes.insert(layout.Nodes.end(), { corners + 3 * node.First, node.Count, box, 0 });
      }
      AppendBox(layout.Primitives, node.Bounds);
    }
    const std::vector<double>& points = mesh->Polygons().Points;
    for (const int32_t v : mesh->Triangles())
    {
      AppendTexel(layout.Primitives, points[3 * v], points[3 * v + 1], points[3 * v + 2], 0);
    }
    facets.insert(facets.end(), mesh->TriangleFacets().begin(), mesh->TriangleFacets().end());
    facetSlot += static_cast<int32_t>(mesh->TriangleFacets().size());
  }
  const int32_t facetTable = 4 * static_cast<int32_t>(layout.Nodes.size() / 4);
  facets.resize((facets.size() + 3) / 4 * 4, -1);
  layout.Nodes.insert(layout.Nodes.end(), facets.begin(), facets.end());
  for (const auto& [field, first] : facetFixups)
  {
    layout.Nodes[field] = facetTable + first;
  }
  for (const auto& [slot, mesh] : meshSlots)
  {
    layout.Nodes[slot] = roots[mesh];
  }
}
}

GpuLayout FlattenForGpu(const Scene& scene)
{
  GpuLayout layout;
  if (scene.Root < 0)
  {
    return layout;
  }
  layout.Root = scene.Root;
  layout.Height = scene.Height();
  layout.GlobalPrimitiveCount = static_cast<int64_t>(scene.Primitives.size());
  MeshSlots meshSlots;
  AppendScene(layout, scene, meshSlots);
  AppendMeshes(layout, meshSlots);
  return layout;
}

GpuLayout FlattenInstancesForGpu(const std::vector<const Scene*>& objects,
  const std::vector<ObjectInstance>& instances, const TopLevelBVH& bvh)
{
  GpuLayout layout;
  MeshSlots meshSlots;
  std::vector<int32_t> roots, firstPrimitives;
  for (const Scene* object : objects)
  {
    const int32_t nodeOffset = static_cast<int32_t>(layout.Nodes.size() / 4);
    roots.push_back(object->Root < 0 ? -1 : object->Root + nodeOffset);
    firstPrimitives.push_back(
      static_cast<int32_t>(layout.Primitives.size() / (4 * GpuPrimitiveTexels)));
    if (object->Root >= 0)
    {
      layout.Height = std::max(layout.Height, object->Height());
    }
    AppendScene(layout, *object, meshSlots);
  }
  if (instances.empty())
  {
    AppendMeshes(layout, meshSlots);
    return layout;
  }

  // Global primitive ids, in instance order.
  std::vector<int64_t> globalFirst(instances.size());
  for (size_t k = 0; k < instances.size(); ++k)
  {
    globalFirst[k] = layout.GlobalPrimitiveCount;
    layout.GlobalPrimitiveCount +=
      static_cast<int64_t>(objects[instances[k].Object]->Primitives.size());
  }

  layout.InstanceCount = static_cast<int32_t>(instances.size());
  layout.BVHRoot = static_cast<int32_t>(layout.Nodes.size() / 4);
  layout.InstanceFirst = layout.BVHRoot + static_cast<int32_t>(bvh.Nodes.size());
  for (const TopLevelBVH::Node& node : bvh.Nodes)
  {
    layout.Nodes.insert(layout.Nodes.end(), { node.Left, node.Right, node.First, node.Count });
    AppendBox(layout.Bounds, node.Bounds);
  }
  for (const int32_t k : bvh.Order)
  {
    const ObjectInstance& instance = instances[k];
    layout.Nodes.insert(layout.Nodes.end(),
      { roots[instance.Object], firstPrimitives[instance.Object],
        static_cast<int32_t>(globalFirst[k]), 0 });
    for (int row = 0; row < 3; ++row)
    {
      const double* m = instance.Inverse + 4 * row;
      AppendTexel(layout.Bounds, m[0], m[1], m[2], m[3]);
    }
  }
  AppendMeshes(layout, meshSlots);
  return layout;
}

std::string GpuPrimitiveDefines(const GpuLayout& layout)
{
  return std::string(layout.HasTorus ? "\n#define CSG_HAS_TORUS" : "") +
    (layout.HasMesh ? "\n#define CSG_HAS_MESH" : "");
}

GpuStackSizes StackSizesForHeight(int32_t height)
{
  // Zero-sized GLSL arrays are illegal: a single leaf still gets one slot each.
  const int h = std::max<int32_t>(height, 1);
  return { 2 * h + 1, h, h };
}
}
