// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgNaryBoolean_h
#define csgNaryBoolean_h

#include "csgBooleanFunction.h"
#include "csgMesh.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace csg
{
struct NaryBooleanOptions
{
  int NumberOfThreads = 0;     // 0: all hardware threads
  int LeafSize = 20;           // F_max: brute-force CSGVERTICES at or below this many facets
  int ParallelThreshold = 80;  // cells with fewer facets are explored sequentially
  bool OutputTriangles = true; // false keeps convex output facets as polygons
  /** Per input (absent: 0): 1 where the input is this kernel's own result rounded to
   * doubles, as the next boolean of a chain gets it. Rounding may make it cross itself by a
   * rounding unit where it has slivers; such an input is not searched for self-crossings (its
   * shells still follow the positive rule). */
  std::vector<uint8_t> RoundedResults;
  /** Called with a fraction in [0, 1]; returning false aborts (the result is then empty). */
  std::function<bool(double)> Progress;
};

struct NaryBooleanStatistics
{
  double TopologySeconds = 0;   // facet planes, adjacency, incidence (§5.1)
  double KdVerticesSeconds = 0; // KD exploration with vertex classification (§6)
  double FacetsSeconds = 0;     // looplets, facet assembly and tessellation (§5)
  double TotalSeconds = 0;
  double VoxelSize = 0;     // volumetric: the level sets' voxel (0: the exact kernel)
  double ErrorEstimate = 0; // volumetric: how far the surface may lie from the true one
  int64_t InputFacets = 0;
  int64_t KdNodes = 0;       // cells visited
  int64_t KdLeaves = 0;      // cells where CSGVERTICES ran
  int64_t KdPrunedCells = 0; // f(I(c)) decided
  int64_t KdCopiedCells = 0; // one input undecided: its facets copied
  int KdMaxDepth = 0;
  std::array<int64_t, 3> VerticesByOrder{ { 0, 0, 0 } };
  int64_t Looplets = 0;
  int64_t OutputFacets = 0;    // loops with holes, before tessellation
  int64_t Errors = 0;          // inconsistencies met (unclosed loops, failed tessellations, ...)
  int64_t CollapsedFacets = 0; // pieces of no area once rounded (left out, or kept to pair edges)
  int64_t InvertedFacets = 0;  // triangles rounding turned over, kept so the surface is closed
  int64_t DroppedShells = 0;   // input shells bounding nothing (positive rule)
  int64_t SnapCrossings = 0;   // facet pairs of one input the snap made cross (csgInputShells)
  int64_t SplitShells = 0;     // inputs added: shells of inputs whose shells cross (csgShellSplit)
  int64_t PredicatesFiltered = 0; // side tests the floating-point filter decided
  int64_t PredicatesExact = 0;    // ... and those it could not, decided in integers
  int Threads = 1;
};

/** The result polyhedron: shared points, polygons, and where each polygon came from. */
struct NaryBooleanResult
{
  bool Ok = false;
  std::string ErrorMessage; // set when Ok is false: bad input or aborted
  std::vector<double> Points;
  std::vector<int64_t> PolygonOffsets{ 0 };
  std::vector<int64_t> PolygonVertices;
  std::vector<int32_t> InputIndex;  // per polygon: which input mesh the facet belongs to
  std::vector<int64_t> InputCellId; // per polygon: the facet's cell id in that input
  std::vector<uint8_t> Flipped;     // per polygon: 1 where orientation is reversed (F^-)
  NaryBooleanStatistics Statistics;

  int64_t GetNumberOfPolygons() const { return static_cast<int64_t>(PolygonOffsets.size()) - 1; }
};

/**
 * QuickCSG: the boolean function `f` of the `inputs` in one output-sensitive KD exploration
 * (Douze, Franco, Raffin). Inputs must be closed, consistently oriented, finite meshes;
 * otherwise the result is empty with Ok false and a message saying which input and why.
 */
NaryBooleanResult ComputeNaryBoolean(
  const std::vector<Mesh>& inputs, const BooleanFunction& f, const NaryBooleanOptions& options);
}

#endif
