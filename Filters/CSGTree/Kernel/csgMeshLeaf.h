// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgMeshLeaf_h
#define csgMeshLeaf_h

#include "csgGeometry.h"
#include "csgMesh.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace csg
{
/**
 * A polyhedral leaf of the scene (PrimitiveType::Mesh): a closed, outward-oriented polygon
 * mesh in object space, as OpenSCAD's polyhedron(), import(), hull() and extrusions make.
 * The optimizer treats it as any primitive, by its box. CSG -> mesh hands its polygons to
 * the n-ary boolean as they are; the ray tracer crosses its triangles through a BVH, a
 * crossing entering where the ray runs against the facet's normal. Immutable once made, so
 * that leaves and scenes share it.
 */
class MeshLeaf
{
public:
  /** A crossing of the line o + t d with the surface, in object space. */
  struct Crossing
  {
    double T = 0;
    Vec3 Normal; // unit, outward
    int32_t Facet = -1;
    bool Enter = false;
  };

  /**
   * The leaf of `polygons`, which must be closed (every edge used once in each direction),
   * with finite points, valid indices and facets of three or more distinct points. A mesh
   * oriented inside out as a whole is turned outward. Null, with *error saying what is wrong,
   * otherwise.
   */
  static std::shared_ptr<const MeshLeaf> Make(Mesh polygons, std::string* error);

  const Mesh& Polygons() const { return this->Facets; }
  const Box& Bounds() const { return this->Box_; }
  /** Three point ids per triangle, and the facet of Polygons() each triangle belongs to. */
  const std::vector<int32_t>& Triangles() const { return this->TriangleVertices; }
  const std::vector<int32_t>& TriangleFacets() const { return this->TriangleFacet; }

  /** Inside by the winding number (solid angles), for points off the surface. */
  bool Contains(const Vec3& p) const;

  /** The first crossing with t > tMin; false when the line meets no triangle after tMin. */
  bool FirstCrossing(const Vec3& o, const Vec3& d, double tMin, Crossing& crossing) const;

  /** A node of the triangles' BVH (the root first); a leaf's triangles are Triangles()'
   * First to First + Count - 1. */
  struct BVHNode
  {
    csg::Box Bounds;
    int32_t First = 0; // inner node: its left child (the right one is First + 1)
    int32_t Count = 0; // triangles of a leaf; 0 for an inner node
  };
  const std::vector<BVHNode>& BVH() const { return this->Nodes; }

private:
  void BuildBVH();
  Vec3 Point(int32_t id) const
  {
    const double* p = &this->Facets.Points[3 * static_cast<size_t>(id)];
    return Vec3(p[0], p[1], p[2]);
  }

  Mesh Facets;
  csg::Box Box_;
  std::vector<int32_t> TriangleVertices, TriangleFacet;
  std::vector<BVHNode> Nodes;
};
}

#endif
