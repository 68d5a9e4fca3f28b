// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgPositiveForm_h
#define csgPositiveForm_h

#include "csgScene.h"

#include <cstdint>
#include <vector>

namespace csg
{
/**
 * A node of the positive form (paper §2.3.1): union and intersection only, complements
 * on the leaves. Difference nodes appear only when the tree was taken as is
 * (ToPositiveForm with pushComplements false); the later phases leave them alone.
 */
struct PositiveNode
{
  NodeType Type = NodeType::Primitive;
  bool Negated = false;          // leaves only: the complement of the primitive
  int32_t Left = -1, Right = -1; // children of an operation
  int32_t Primitive = -1;        // primitive id (into the scene's Primitives) of a leaf
};

/**
 * The tree the optimizer phases rewrite; primitives stay in the scene it came from.
 * Nodes not under the root are garbage that ToGeneralForm drops.
 */
struct PositiveTree
{
  std::vector<PositiveNode> Nodes;
  int32_t Root = -1;

  int32_t Add(const PositiveNode& node);
  /** The nodes under the root, children before parents, without recursion. */
  std::vector<int32_t> PostOrder() const;
};

/**
 * The scene's tree in positive form: differences become intersections with a complement
 * (A - B = A n ~B) and complements are pushed down to the leaves by De Morgan, in
 * pre-order. With pushComplements false the tree is copied unchanged (differences kept).
 * Requires Scene::Finalize().
 */
PositiveTree ToPositiveForm(const Scene& scene, bool pushComplements = true);

/**
 * How a positive-form operation over children that are complements (or not) is written
 * without complements: Type over the children, swapped when Swap, the whole being the
 * complement of that when Negated. E.g. x n ~y is x - y; x u ~y is ~(y - x).
 */
struct GeneralOperation
{
  NodeType Type;
  bool Swap;
  bool Negated;
};
GeneralOperation ToGeneralOperation(NodeType type, bool leftNegated, bool rightNegated);

/**
 * Per node, the bounds it will have in general form (Scene::Finalize's rules applied to
 * ToGeneralForm's output), ignoring its own complement: a complemented leaf keeps its
 * primitive's bounds, as the paper's spatial optimization wants. Indexed by node id.
 */
std::vector<Box> GeneralFormBounds(
  const PositiveTree& tree, const std::vector<Primitive>& primitives);

/**
 * Back to general form in post-order (paper §2.3.1): the complements are removed from the
 * children of each node by ToGeneralOperation, so a complemented leaf ends as the right
 * operand of a difference. Returns a finalized scene with the given primitives, ids kept.
 * A tree whose root comes out complemented has no general form without a universe
 * primitive; every positive form of a scene's tree comes out uncomplemented, because the
 * rewrites keep the Boolean function and with it the root's complement flag.
 */
Scene ToGeneralForm(const PositiveTree& tree, const std::vector<Primitive>& primitives);
}

#endif
