// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgTopLevelBVH_h
#define csgTopLevelBVH_h

#include "csgPaperScenes.h"

#include <cstdint>
#include <vector>

namespace csg
{
/**
 * The top-level BVH of an ObjectScene (Ulyanov, Bogolepov, Turlapov §4, Satellites): a
 * binary tree over the world bounds of the instances, whose leaves hold up to
 * TopLevelLeafSize instances, each traced in its own object's tree. It is rebuilt from
 * scratch whenever a transform changes (no refit: moving objects degrade a refitted tree),
 * which is cheap: an object median split on the longest axis of the centroid bounds, by
 * std::nth_element, is O(n log n) and balanced, so the depth never exceeds
 * TopLevelMaxDepth for up to 2^30 instances (the size of the GPU traversal's stack).
 */
constexpr int TopLevelLeafSize = 4;
constexpr int TopLevelMaxDepth = 32;

struct TopLevelBVH
{
  struct Node
  {
    Box Bounds;
    int32_t Left = -1, Right = -1; // children of an interior node
    int32_t First = 0, Count = 0;  // a leaf (Count > 0): Order[First, First + Count)
  };
  std::vector<Node> Nodes;    // Nodes[0] is the root; empty without instances
  std::vector<int32_t> Order; // instance ids, leaf after leaf
  int32_t Depth = 0;          // nodes on the longest root-to-leaf path
};

/** Builds the BVH over one box per instance (empty boxes are allowed and never hit). */
TopLevelBVH BuildTopLevelBVH(const std::vector<Box>& instanceBounds);

/** World bounds of an object-space box under a 3x4 world-from-object transform. */
Box TransformBox(const double transform[12], const Box& box);

/**
 * World bounds of every instance: its object's root bounds, transformed (all of space for
 * an unbounded object, nothing for an empty one). Objects are finalized.
 */
std::vector<Box> InstanceBounds(
  const std::vector<const Scene*>& objects, const std::vector<ObjectInstance>& instances);
}

#endif
