// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgTessellation_h
#define csgTessellation_h

#include "csgGeometry.h"
#include "csgMesh.h"

#include <cstdint>
#include <vector>

namespace csg
{
/**
 * Planar polygons with holes to triangles (QuickCSG §5.5 ends with a GLU tessellation, as
 * here). Loops follow the positive winding rule around `normal`: outer loops counter-clockwise,
 * holes clockwise. One Tessellator per thread.
 */
class Tessellator
{
public:
  Tessellator();
  ~Tessellator();
  Tessellator(const Tessellator&) = delete;
  Tessellator& operator=(const Tessellator&) = delete;

  /** Appends triangles (three point ids each, counter-clockwise around `normal`) of the loops
   * `loopPoints[loopOffsets[l] .. loopOffsets[l+1])`, flipped towards the constrained
   * Delaunay triangulation (no fans of slivers). Loops that cross by a rounding error are
   * retried with each crossing snapped to its nearest loop point. False when they still
   * cross (the tessellator would have to create points) or GLU reports an error. */
  bool Tessellate(const std::vector<int32_t>& loopOffsets, const std::vector<int32_t>& loopPoints,
    const Vec3* points, const Vec3& normal, std::vector<int32_t>& triangles);

  /** Region overlay: the boundary of the part of the plane where the loops' winding number is
   * positive (or negative, `negative`), as loops (outer ones counter-clockwise around `normal`,
   * holes clockwise). Where loops cross, new points are appended to `created`, numbered from
   * `firstCreated`. */
  bool Overlay(const std::vector<int32_t>& loopOffsets, const std::vector<int32_t>& loopPoints,
    const Vec3* points, const Vec3& normal, bool negative, int32_t firstCreated,
    std::vector<Vec3>& created, std::vector<int32_t>& boundaryOffsets,
    std::vector<int32_t>& boundaryPoints);

  struct Internal; // GLU state, defined in the .cxx

private:
  Internal* Impl;
};

/**
 * Facets of `mesh` with the same label (one plane each: the pieces that booleans left of one
 * facet of a primitive) merged into one polygon with holes and tessellated again as a whole,
 * so that a cascade of booleans does not pile the slivers of each step's tessellation onto
 * the next one. Points only merged facets used are dropped. A region whose boundary does not
 * close into loops, or whose tessellation does not cover it, keeps its facets. Returns, per
 * facet of the new mesh, the old facet it comes from (one of its region for a merged one).
 */
std::vector<int64_t> RetessellateRegions(Mesh& mesh, const std::vector<int64_t>& labels);
}

#endif
