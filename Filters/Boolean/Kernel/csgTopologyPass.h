// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgTopologyPass_h
#define csgTopologyPass_h

#include "csgGeometry.h"
#include "csgMesh.h"
#include "csgPlaneGeometry.h"
#include "csgWindingNumbers.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
/**
 * All inputs as one set of convex facets (QuickCSG §5.1): planes, edge adjacency and
 * vertex-facet incidence. The input points are snapped once to the grid fitted to the joint
 * box (OriginalPoints are the snapped positions, GridPoints the same in steps); the working
 * frame is the grid (Points are GridPoints in steps), each facet has its exact plane, and
 * every predicate is exact with symbolic perturbation.
 * Facet f has corners FacetPoints[FacetOffsets[f] .. FacetOffsets[f+1]) counter-clockwise seen
 * from outside; the slot k of a corner also names the edge from corner k to corner k+1, and
 * FacetNeighbors[slot] is the facet across it.
 */
struct Topology
{
  int NumberOfMeshes = 0;
  std::vector<Vec3> Points;         // working frame: grid steps
  std::vector<Vec3> OriginalPoints; // input frame, snapped
  SnapGrid Grid;
  std::vector<GridPoint> GridPoints;
  std::vector<IntPlane> IntPlanes;
  WindingNumbers Winding;
  std::vector<int32_t> PointMesh;
  std::vector<int32_t> FacetOffsets{ 0 };
  std::vector<int32_t> FacetPoints;
  std::vector<int32_t> FacetNeighbors;
  std::vector<Plane> Planes;    // working frame
  std::vector<Box> FacetBounds; // working frame
  std::vector<int32_t> FacetMesh;
  std::vector<int64_t> FacetInputCell;
  std::vector<int32_t> MeshFacetBegin; // facets of mesh m: [MeshFacetBegin[m], MeshFacetBegin[m+1])
  std::vector<int32_t> PointFacetOffsets;
  std::vector<int32_t> PointFacets; // facets incident to each point
  Box Bounds;                       // working frame

  int32_t GetNumberOfFacets() const { return static_cast<int32_t>(FacetOffsets.size()) - 1; }
  /** The diagonal of Bounds in world units (the working frame is in steps). */
  double WorldDiagonal() const { return std::ldexp(Bounds.Diagonal(), -Grid.GetExponent()); }
  int32_t Begin(int32_t f) const { return FacetOffsets[f]; }
  int32_t End(int32_t f) const { return FacetOffsets[f + 1]; }
  int32_t Size(int32_t f) const { return FacetOffsets[f + 1] - FacetOffsets[f]; }
  /** Slot index of the edge of facet `f` shared with `neighbor`, or -1. */
  int32_t EdgeSlot(int32_t f, int32_t neighbor) const
  {
    for (int32_t s = Begin(f); s < End(f); ++s)
    {
      if (FacetNeighbors[s] == neighbor)
      {
        return s;
      }
    }
    return -1;
  }
  /** The point at the end of the edge of slot `s`. */
  int32_t SlotEnd(int32_t f, int32_t s) const
  {
    return FacetPoints[s + 1 < End(f) ? s + 1 : Begin(f)];
  }
};

/**
 * Validates the inputs (finite coordinates, valid ids, closed and consistently oriented),
 * triangulates the polygons that are not exactly planar and convex on the grid, absorbs
 * those without area into their neighbours, and fills `topology`. Returns an empty string on
 * success, else a message naming the input.
 */
std::string BuildTopology(const std::vector<Mesh>& inputs, Topology& topology);
}

#endif
