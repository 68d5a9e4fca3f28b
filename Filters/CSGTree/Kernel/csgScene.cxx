// SPDX-License-Identifier: BSD-3-Clause
#include "csgScene.h"

#include <cmath>
#include <limits>

namespace csg
{
const char* OperationName(NodeType type)
{
  switch (type)
  {
    case NodeType::Union:
      return "union";
    case NodeType::Intersection:
      return "intersection";
    case NodeType::Difference:
      return "difference";
    case NodeType::Primitive:
      break;
  }
  return nullptr;
}

int32_t Scene::AddPrimitive(const Primitive& primitive)
{
  this->Primitives.push_back(primitive);
  return static_cast<int32_t>(this->Primitives.size()) - 1;
}

int32_t Scene::AddLeaf(int32_t primitive)
{
  Node node;
  node.Primitive = primitive;
  this->Nodes.push_back(node);
  return static_cast<int32_t>(this->Nodes.size()) - 1;
}

int32_t Scene::AddOperation(NodeType type, int32_t left, int32_t right)
{
  Node node;
  node.Type = type;
  node.Left = left;
  node.Right = right;
  this->Nodes.push_back(node);
  return static_cast<int32_t>(this->Nodes.size()) - 1;
}

bool Scene::Finalize(std::string* error)
{
  const auto fail = [error](const std::string& message) {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  const int32_t n = static_cast<int32_t>(this->Nodes.size());
  const int32_t np = static_cast<int32_t>(this->Primitives.size());
  if (this->Root < 0 || this->Root >= n)
  {
    return fail(
      "root " + std::to_string(this->Root) + " is not a node id (" + std::to_string(n) + " nodes)");
  }
  this->Parents.assign(n, -1);
  for (int32_t i = 0; i < n; ++i)
  {
    const Node& node = this->Nodes[i];
    if (node.Type == NodeType::Primitive)
    {
      if (node.Primitive < 0 || node.Primitive >= np)
      {
        return fail("node " + std::to_string(i) + ": primitive " + std::to_string(node.Primitive) +
          " out of range (" + std::to_string(np) + " primitives)");
      }
      continue;
    }
    for (const int32_t child : { node.Left, node.Right })
    {
      if (child < 0 || child >= n)
      {
        return fail("node " + std::to_string(i) + ": child " + std::to_string(child) +
          " out of range (" + std::to_string(n) + " nodes)");
      }
      if (this->Parents[child] != -1 || child == this->Root)
      {
        return fail("node " + std::to_string(i) + ": node " + std::to_string(child) +
          (child == this->Root
              ? " is the root"
              : " is already a child of node " + std::to_string(this->Parents[child])) +
          " (CSG nodes form a tree)");
      }
      this->Parents[child] = i;
    }
  }

  // Bounds bottom-up in Kahn order: a node is done once both its children are.
  std::vector<uint8_t> pending(n, 0);
  std::vector<int32_t> ready;
  for (int32_t i = 0; i < n; ++i)
  {
    pending[i] = this->Nodes[i].Type == NodeType::Primitive ? 0 : 2;
    if (pending[i] == 0)
    {
      ready.push_back(i);
    }
  }
  this->Bounds.assign(n, Box());
  int32_t done = 0;
  while (!ready.empty())
  {
    const int32_t i = ready.back();
    ready.pop_back();
    ++done;
    const Node& node = this->Nodes[i];
    switch (node.Type)
    {
      case NodeType::Primitive:
        this->Bounds[i] = PrimitiveBounds(this->Primitives[node.Primitive]);
        break;
      case NodeType::Union:
        this->Bounds[i] = this->Bounds[node.Left];
        this->Bounds[i].Add(this->Bounds[node.Right]);
        break;
      case NodeType::Intersection:
        this->Bounds[i] = this->Bounds[node.Left].Intersection(this->Bounds[node.Right]);
        break;
      case NodeType::Difference:
        this->Bounds[i] = this->Bounds[node.Left];
        break;
    }
    const int32_t parent = this->Parents[i];
    if (parent != -1 && --pending[parent] == 0)
    {
      ready.push_back(parent);
    }
  }
  if (done < n)
  {
    // With one parent per node, the nodes never completed are exactly those on cycles.
    int32_t first = 0;
    while (pending[first] == 0)
    {
      ++first;
    }
    return fail("node " + std::to_string(first) + " is on a cycle");
  }
  return true;
}

bool Scene::Contains(int32_t node, const Vec3& p) const
{
  // Post-order with an explicit stack; ~id marks "combine the two values on top".
  thread_local std::vector<int32_t> todo;
  thread_local std::vector<uint8_t> values;
  todo.assign(1, node);
  values.clear();
  while (!todo.empty())
  {
    const int32_t id = todo.back();
    todo.pop_back();
    if (id < 0)
    {
      const bool right = values.back();
      values.pop_back();
      const bool left = values.back();
      switch (this->Nodes[~id].Type)
      {
        case NodeType::Union:
          values.back() = left || right;
          break;
        case NodeType::Intersection:
          values.back() = left && right;
          break;
        default:
          values.back() = left && !right;
          break;
      }
      continue;
    }
    const Box& box = this->Bounds[id];
    const bool inBox = box.lo.x <= p.x && p.x <= box.hi.x && box.lo.y <= p.y && p.y <= box.hi.y &&
      box.lo.z <= p.z && p.z <= box.hi.z;
    const Node& n = this->Nodes[id];
    if (!inBox)
    {
      values.push_back(false);
    }
    else if (n.Type == NodeType::Primitive)
    {
      values.push_back(PrimitiveContains(this->Primitives[n.Primitive], p));
    }
    else
    {
      todo.push_back(~id);
      todo.push_back(n.Right);
      todo.push_back(n.Left);
    }
  }
  return values.back();
}

int32_t Scene::Height() const
{
  std::vector<std::pair<int32_t, int32_t>> todo{ { this->Root, 0 } };
  int32_t height = 0;
  while (!todo.empty())
  {
    const auto [id, depth] = todo.back();
    todo.pop_back();
    height = std::max(height, depth);
    const Node& n = this->Nodes[id];
    if (n.Type != NodeType::Primitive)
    {
      todo.push_back({ n.Left, depth + 1 });
      todo.push_back({ n.Right, depth + 1 });
    }
  }
  return height;
}

//------------------------------------------------------------------------------
Scene Subtree(const Scene& scene, int32_t root, std::vector<int32_t>* kept)
{
  const size_t n = scene.Nodes.size();
  std::vector<int32_t> nodeId(n, -1), primId(scene.Primitives.size(), -1);
  std::vector<int32_t> todo{ root };
  while (!todo.empty())
  {
    const int32_t i = todo.back();
    todo.pop_back();
    nodeId[i] = 0;
    const Node& node = scene.Nodes[i];
    if (node.Type == NodeType::Primitive)
    {
      primId[node.Primitive] = 0;
    }
    else
    {
      todo.push_back(node.Left);
      todo.push_back(node.Right);
    }
  }
  Scene out;
  if (kept)
  {
    kept->clear();
  }
  for (size_t p = 0; p < primId.size(); ++p)
  {
    if (primId[p] == 0)
    {
      primId[p] = out.AddPrimitive(scene.Primitives[p]);
      if (kept)
      {
        kept->push_back(static_cast<int32_t>(p));
      }
    }
  }
  for (size_t i = 0; i < n; ++i)
  {
    if (nodeId[i] == 0)
    {
      const Node& node = scene.Nodes[i];
      nodeId[i] = node.Type == NodeType::Primitive
        ? out.AddLeaf(primId[node.Primitive])
        : out.AddOperation(node.Type, nodeId[node.Left], nodeId[node.Right]);
    }
  }
  out.Root = nodeId[root];
  return out;
}

bool FramingBounds(const Scene& scene, Box& box)
{
  box = scene.Bounds[scene.Root];
  Box finite;
  for (const Primitive& primitive : scene.Primitives)
  {
    if (primitive.Type != PrimitiveType::Halfspace)
    {
      finite.Add(PrimitiveBounds(primitive));
    }
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!std::isfinite(box.lo[axis]))
    {
      box.lo[axis] = finite.lo[axis];
    }
    if (!std::isfinite(box.hi[axis]))
    {
      box.hi[axis] = finite.hi[axis];
    }
  }
  return !box.Empty() && std::isfinite(Norm(box.hi - box.lo));
}
}
