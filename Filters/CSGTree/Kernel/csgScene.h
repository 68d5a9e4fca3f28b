// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgScene_h
#define csgScene_h

#include "csgGeometry.h" // Vec3, Box: shared with the boolean kernel

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace csg
{
enum class PrimitiveType : uint8_t
{
  Sphere,
  Box,
  Cylinder,
  Cone,
  Torus,
  Halfspace,
  Mesh
};

class MeshLeaf;

/** Name used in scene files ("sphere", "box", ...). */
const char* PrimitiveTypeName(PrimitiveType type);

/**
 * One closed, outward-oriented primitive solid in object space, optionally placed in the
 * world by an affine transform. The parameters are packed the same way for every type so
 * that a primitive is one fixed-size record (the GPU twin uploads it as is):
 *
 *   type       A        B        R0       R1
 *   sphere     center   -        radius   -
 *   box        min      max      -        -
 *   cylinder   p0       p1       radius   radius
 *   cone       p0       p1       r0       r1      (frustum: radius r0 at p0, r1 at p1)
 *   torus      center   axis     major    minor
 *   halfspace  point    normal   -        -       (inside: (x - point) . normal < 0)
 *   mesh       -        -        -        -       (the polyhedron in Mesh, csgMeshLeaf.h)
 *
 * Axis and normal need not be unit vectors: they are stored as given so that files round
 * trip bit for bit. Face ids: box 0..5 = -x, +x, -y, +y, -z, +z; cylinder and cone
 * 0 = side, 1 = cap at p0, 2 = cap at p1; mesh: the facet; the others 0.
 */
struct Primitive
{
  PrimitiveType Type = PrimitiveType::Sphere;
  Vec3 A, B;
  double R0 = 0, R1 = 0;
  std::shared_ptr<const MeshLeaf> Mesh; // PrimitiveType::Mesh only, shared by copies

  // World from object (Transform) and object from world (Inverse), 3x4 row-major; the
  // last row of the affine 4x4 is 0 0 0 1. Identity when HasTransform is false.
  bool HasTransform = false;
  double Transform[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
  double Inverse[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };

  // Colour attribute (RGBA in [0, 1]), e.g. from OpenSCAD's color(); rendering only.
  bool HasColor = false;
  double Color[4] = { 1, 1, 1, 1 };
};

Primitive MakeSphere(const Vec3& center, double radius);
Primitive MakeBox(const Vec3& min, const Vec3& max);
Primitive MakeCylinder(const Vec3& p0, const Vec3& p1, double radius);
Primitive MakeCone(const Vec3& p0, const Vec3& p1, double r0, double r1);
Primitive MakeTorus(const Vec3& center, const Vec3& axis, double major, double minor);
Primitive MakeHalfspace(const Vec3& point, const Vec3& normal);
Primitive MakeMesh(std::shared_ptr<const MeshLeaf> mesh);

/**
 * Sets the world-from-object transform from a row-major affine 4x4 and stores its inverse.
 * Returns false (primitive unchanged) when the last row is not 0 0 0 1 or the linear part
 * is singular.
 */
bool SetTransform(Primitive& primitive, const double matrix[16]);

/**
 * Empty string when the parameters describe a proper closed solid (finite numbers,
 * positive radii, 0 < minor < major, distinct cylinder ends, non-zero axis and normal),
 * else what is wrong, naming the field.
 */
std::string CheckPrimitive(const Primitive& primitive);

/** Point membership of the open solid, p in world coordinates. */
bool PrimitiveContains(const Primitive& primitive, const Vec3& p);

/** World-space axis-aligned bounds (infinite along unbounded directions of a halfspace). */
Box PrimitiveBounds(const Primitive& primitive);

// Affine helpers on the 3x4 row-major matrices above.
Vec3 TransformPoint(const double m[12], const Vec3& p);
Vec3 TransformVector(const double m[12], const Vec3& v);
/** Normal transform: transposed linear part of the inverse, i.e. the inverse transpose. */
Vec3 TransformNormal(const double inverse[12], const Vec3& n);

enum class NodeType : uint8_t
{
  Primitive,
  Union,
  Intersection,
  Difference
};

/** Name used in scene files ("union", ...); nullptr for NodeType::Primitive. */
const char* OperationName(NodeType type);

/** A leaf refers to a primitive; an operation to its two children (binary inside). */
struct Node
{
  NodeType Type = NodeType::Primitive;
  int32_t Left = -1, Right = -1; // child node ids of an operation
  int32_t Primitive = -1;        // primitive id of a leaf
};

/**
 * A CSG tree as flat arrays: primitives, nodes and a root. Leaves may share a primitive
 * (the optimizer duplicates leaves), nodes may not share a parent. Nodes not under the
 * root are allowed and ignored by membership and traversal.
 *
 * Finalize() derives Parents and the per-node bounds (the BVH over the tree, paper §2.1
 * after Cameron): union merges, intersection intersects, difference keeps the left
 * bounds. Everything here is iterative: trees may be a million levels deep.
 */
struct Scene
{
  std::vector<Primitive> Primitives;
  std::vector<Node> Nodes;
  int32_t Root = -1;

  // Derived by Finalize().
  std::vector<int32_t> Parents; // -1 for the root and unused nodes
  std::vector<Box> Bounds;

  int32_t AddPrimitive(const Primitive& primitive);
  int32_t AddLeaf(int32_t primitive);
  int32_t AddOperation(NodeType type, int32_t left, int32_t right);

  /**
   * Checks the structure (ids in range, one parent per node, root without parent, no
   * cycle) and computes Parents and Bounds. On failure returns false and names the first
   * offending node in *error.
   */
  bool Finalize(std::string* error = nullptr);

  /**
   * Point membership of the subtree at node, evaluated with an explicit stack and pruned
   * by the node bounds: the exactness oracle for tree rewrites. Requires Finalize().
   */
  bool Contains(int32_t node, const Vec3& p) const;

  /** Longest root-to-leaf path in edges (0 for a single leaf). Requires Finalize(). */
  int32_t Height() const;
};

/**
 * The subtree at `root` as a scene of its own (not finalized), nodes and primitives in their
 * order of creation, which must put children before parents (as the OpenSCAD importer and
 * AddOperation do); *kept, when given, receives the old id of each primitive kept.
 */
Scene Subtree(const Scene& scene, int32_t root, std::vector<int32_t>* kept = nullptr);

/**
 * The bounds a camera frames the finalized scene by: the root's, with each unbounded side
 * (halfspaces) replaced by the finite primitives' bounds. False when nothing finite is left.
 * The CPU reference tracer and the GPU views frame alike through it.
 */
bool FramingBounds(const Scene& scene, Box& box);

/**
 * The subtree at `root` in post-order (children first, left before right) with an explicit
 * stack, since trees may be a million levels deep: `leaf(node)` at each primitive leaf,
 * `combine(node)` at each operation once both children are done. Either returning false
 * stops the walk, and then so does this.
 */
template <class Leaf, class Combine>
bool VisitPostOrder(const Scene& scene, int32_t root, Leaf&& leaf, Combine&& combine)
{
  std::vector<std::pair<int32_t, bool>> stack{ { root, false } };
  while (!stack.empty())
  {
    const auto [node, childrenDone] = stack.back();
    stack.pop_back();
    const Node& n = scene.Nodes[node];
    if (n.Type == NodeType::Primitive)
    {
      if (!leaf(node))
      {
        return false;
      }
    }
    else if (!childrenDone)
    {
      stack.push_back({ node, true });
      stack.push_back({ n.Right, false });
      stack.push_back({ n.Left, false });
    }
    else if (!combine(node))
    {
      return false;
    }
  }
  return true;
}
}

#endif