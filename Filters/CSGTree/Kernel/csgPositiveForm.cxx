// SPDX-License-Identifier: BSD-3-Clause
#include "csgPositiveForm.h"

#include <cassert>
#include <utility>

namespace csg
{
int32_t PositiveTree::Add(const PositiveNode& node)
{
  this->Nodes.push_back(node);
  return static_cast<int32_t>(this->Nodes.size()) - 1;
}

std::vector<int32_t> PositiveTree::PostOrder() const
{
  // Reversed (node, right, left) pre-order is a post-order.
  std::vector<int32_t> order, todo{ this->Root };
  while (!todo.empty())
  {
    const int32_t id = todo.back();
    todo.pop_back();
    order.push_back(id);
    const PositiveNode& n = this->Nodes[id];
    if (n.Type != NodeType::Primitive)
    {
      todo.push_back(n.Left);
      todo.push_back(n.Right);
    }
  }
  return { order.rbegin(), order.rend() };
}

PositiveTree ToPositiveForm(const Scene& scene, bool pushComplements)
{
  struct Task
  {
    int32_t SceneNode;
    bool Negate;
    int32_t Parent; // output node whose child this is, -1 for the root
    bool IsLeft;
  };
  PositiveTree tree;
  tree.Nodes.reserve(scene.Nodes.size());
  std::vector<Task> todo{ { scene.Root, false, -1, true } };
  while (!todo.empty())
  {
    const Task task = todo.back();
    todo.pop_back();
    const Node& in = scene.Nodes[task.SceneNode];
    PositiveNode out;
    bool negateLeft = task.Negate, negateRight = task.Negate;
    switch (in.Type)
    {
      case NodeType::Primitive:
        out.Primitive = in.Primitive;
        out.Negated = task.Negate;
        break;
      case NodeType::Union: // ~(x u y) = ~x n ~y
        out.Type = task.Negate ? NodeType::Intersection : NodeType::Union;
        break;
      case NodeType::Intersection: // ~(x n y) = ~x u ~y
        out.Type = task.Negate ? NodeType::Union : NodeType::Intersection;
        break;
      case NodeType::Difference: // x - y = x n ~y, ~(x - y) = ~x u y
        out.Type = !pushComplements ? NodeType::Difference
                                    : (task.Negate ? NodeType::Union : NodeType::Intersection);
        negateRight = pushComplements && !task.Negate;
        break;
    }
    const int32_t id = tree.Add(out);
    if (task.Parent < 0)
    {
      tree.Root = id;
    }
    else
    {
      (task.IsLeft ? tree.Nodes[task.Parent].Left : tree.Nodes[task.Parent].Right) = id;
    }
    if (in.Type != NodeType::Primitive)
    {
      todo.push_back({ in.Right, negateRight, id, false });
      todo.push_back({ in.Left, negateLeft, id, true });
    }
  }
  return tree;
}

GeneralOperation ToGeneralOperation(NodeType type, bool leftNegated, bool rightNegated)
{
  if (type == NodeType::Difference) // x - y = x n ~y
  {
    type = NodeType::Intersection;
    rightNegated = !rightNegated;
  }
  const bool intersection = type == NodeType::Intersection;
  if (leftNegated == rightNegated)
  {
    // x n y, x u y as they are; ~x n ~y = ~(x u y), ~x u ~y = ~(x n y).
    const NodeType dual = intersection ? NodeType::Union : NodeType::Intersection;
    return { leftNegated ? dual : type, false, leftNegated };
  }
  // x n ~y = x - y; x u ~y = ~(y - x): the difference takes the complemented child on
  // the right for an intersection and on the left for a union.
  return { NodeType::Difference, intersection ? leftNegated : rightNegated, !intersection };
}

std::vector<Box> GeneralFormBounds(
  const PositiveTree& tree, const std::vector<Primitive>& primitives)
{
  std::vector<Box> bounds(tree.Nodes.size());
  std::vector<uint8_t> negated(tree.Nodes.size(), 0);
  for (const int32_t id : tree.PostOrder())
  {
    const PositiveNode& n = tree.Nodes[id];
    if (n.Type == NodeType::Primitive)
    {
      bounds[id] = PrimitiveBounds(primitives[n.Primitive]);
      negated[id] = n.Negated;
      continue;
    }
    const GeneralOperation op = ToGeneralOperation(n.Type, negated[n.Left], negated[n.Right]);
    const Box& left = bounds[op.Swap ? n.Right : n.Left];
    const Box& right = bounds[op.Swap ? n.Left : n.Right];
    switch (op.Type)
    {
      case NodeType::Union:
        bounds[id] = left;
        bounds[id].Add(right);
        break;
      case NodeType::Intersection:
        bounds[id] = left.Intersection(right);
        break;
      default:
        bounds[id] = left;
        break;
    }
    negated[id] = op.Negated;
  }
  return bounds;
}

Scene ToGeneralForm(const PositiveTree& tree, const std::vector<Primitive>& primitives)
{
  Scene scene;
  scene.Primitives = primitives;
  // Per positive node: its scene node and whether that stands for its complement.
  std::vector<std::pair<int32_t, bool>> general(tree.Nodes.size());
  for (const int32_t id : tree.PostOrder())
  {
    const PositiveNode& n = tree.Nodes[id];
    if (n.Type == NodeType::Primitive)
    {
      general[id] = { scene.AddLeaf(n.Primitive), n.Negated };
      continue;
    }
    const auto [left, leftNegated] = general[n.Left];
    const auto [right, rightNegated] = general[n.Right];
    const GeneralOperation op = ToGeneralOperation(n.Type, leftNegated, rightNegated);
    general[id] = { op.Swap ? scene.AddOperation(op.Type, right, left)
                            : scene.AddOperation(op.Type, left, right),
      op.Negated };
  }
  assert(!general[tree.Root].second && "a complemented root has no general form");
  scene.Root = general[tree.Root].first;
  scene.Finalize();
  return scene;
}
}
