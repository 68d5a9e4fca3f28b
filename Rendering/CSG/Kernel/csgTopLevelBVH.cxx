// SPDX-License-Identifier: BSD-3-Clause
#include "csgTopLevelBVH.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace csg
{
namespace
{
double Centroid(const Box& b, int axis)
{
  return b.Empty() ? 0 : 0.5 * (b.lo[axis] + b.hi[axis]);
}
}

TopLevelBVH BuildTopLevelBVH(const std::vector<Box>& instanceBounds)
{
  TopLevelBVH bvh;
  const int32_t n = static_cast<int32_t>(instanceBounds.size());
  if (n == 0)
  {
    return bvh;
  }
  bvh.Order.resize(n);
  for (int32_t i = 0; i < n; ++i)
  {
    bvh.Order[i] = i;
  }
  bvh.Nodes.reserve(2 * static_cast<size_t>(n / TopLevelLeafSize + 1));

  // Iterative top-down split: (node, depth) of every range still to split.
  struct Pending
  {
    int32_t Node, Depth;
  };
  std::vector<Pending> pending;
  bvh.Nodes.emplace_back();
  bvh.Nodes[0].First = 0;
  bvh.Nodes[0].Count = n;
  pending.push_back({ 0, 1 });
  while (!pending.empty())
  {
    const Pending p = pending.back();
    pending.pop_back();
    bvh.Depth = std::max(bvh.Depth, p.Depth);
    TopLevelBVH::Node node = bvh.Nodes[p.Node];
    Box centroids;
    for (int32_t i = node.First; i < node.First + node.Count; ++i)
    {
      const Box& b = instanceBounds[bvh.Order[i]];
      node.Bounds.Add(b);
      if (!b.Empty())
      {
        centroids.Add(Vec3(Centroid(b, 0), Centroid(b, 1), Centroid(b, 2)));
      }
    }
    if (node.Count > TopLevelLeafSize)
    {
      int axis = 0;
      if (!centroids.Empty())
      {
        const Vec3 extent = centroids.hi - centroids.lo;
        axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
      }
      const int32_t half = node.Count / 2;
      auto begin = bvh.Order.begin() + node.First;
      std::nth_element(begin, begin + half, begin + node.Count, [&](int32_t a, int32_t b) {
        return Centroid(instanceBounds[a], axis) < Centroid(instanceBounds[b], axis);
      });
      TopLevelBVH::Node left, right;
      left.First = node.First;
      left.Count = half;
      right.First = node.First + half;
      right.Count = node.Count - half;
      node.Left = static_cast<int32_t>(bvh.Nodes.size());
      node.Right = node.Left + 1;
      node.Count = 0;
      bvh.Nodes.push_back(left);
      bvh.Nodes.push_back(right);
      pending.push_back({ node.Left, p.Depth + 1 });
      pending.push_back({ node.Right, p.Depth + 1 });
    }
    bvh.Nodes[p.Node] = node;
  }
  return bvh;
}

Box TransformBox(const double transform[12], const Box& box)
{
  Box out;
  if (box.Empty())
  {
    return out;
  }
  for (int i = 0; i < 3; ++i)
  {
    if (!std::isfinite(box.lo[i]) || !std::isfinite(box.hi[i]))
    {
      // An unbounded side maps onto all of space (and inf * 0 would be NaN).
      const double inf = std::numeric_limits<double>::infinity();
      return Box{ Vec3(-inf, -inf, -inf), Vec3(inf, inf, inf) };
    }
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    const Vec3 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
      (corner & 4) ? box.hi.z : box.lo.z);
    out.Add(TransformPoint(transform, p));
  }
  return out;
}

std::vector<Box> InstanceBounds(
  const std::vector<const Scene*>& objects, const std::vector<ObjectInstance>& instances)
{
  std::vector<Box> bounds;
  bounds.reserve(instances.size());
  for (const ObjectInstance& instance : instances)
  {
    const Scene& object = *objects[instance.Object];
    bounds.push_back(
      object.Root < 0 ? Box() : TransformBox(instance.Transform, object.Bounds[object.Root]));
  }
  return bounds;
}
}
