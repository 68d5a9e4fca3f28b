// SPDX-License-Identifier: BSD-3-Clause
// A facet's output loops to polygons once their vertices are rounded to output positions (the
// tessellation closing QuickCSG's CSGFACETS, §5.5): one convex loop as it is, else triangles by
// the loops' winding number; fins and touches the rounding made are cut or taken back with
// triangles of no area, and where it made loops overlap, the loops before merging are
// triangulated on their exact points. Every way keeps the facet's boundary, so that each edge
// is walked as its neighbouring facets walk it.
#ifndef csgLoopTessellation_h
#define csgLoopTessellation_h

#include "csgFacetAssembly.h"

#include <cstdint>
#include <vector>

namespace csg
{
/** What one block of facet groups outputs; blocks are fixed ranges of groups, so concatenating
 * them in order gives the same polygons whatever the thread count. */
struct FacetOutput : FacetPolygons<int32_t>
{
  /** Where the polygons end, to take back those added after it. */
  struct Mark
  {
    size_t Polygons;
    int64_t Collapsed, Inverted;
  };
  Mark Save() const { return { this->Facet.size(), this->Collapsed, this->Inverted }; }
  void Restore(const Mark& m)
  {
    this->Offsets.resize(m.Polygons + 1);
    this->Vertices.resize(this->Offsets.back());
    this->Facet.resize(m.Polygons);
    this->Flipped.resize(m.Polygons);
    this->Collapsed = m.Collapsed;
    this->Inverted = m.Inverted;
  }
};

/** Emits one facet's loops at a time into a FacetOutput (one per thread: it keeps buffers). */
class LoopTessellator
{
public:
  LoopTessellator(const Topology& t, const std::vector<OutputVertex>& vertices,
    const std::vector<Vec3>& positions, const std::vector<int32_t>& same, bool triangles)
    : T(t)
    , Vertices(vertices)
    , Positions(positions)
    , Same(same)
    , Triangles(triangles)
  {
  }

  /**
   * The polygons of `facet` (kept `flipped` or not) from its loops over output vertex ids:
   * `loops` with one id per output position (`same`), which this may change, and `unmerged`
   * as the exploration found them.
   */
  void Emit(int32_t facet, bool flipped, std::vector<int32_t>& loopOffsets,
    std::vector<int32_t>& loopPoints, std::vector<int32_t>& unmergedOffsets,
    std::vector<int32_t>& unmergedPoints, FacetOutput& out);

private:
  bool EmitConvex(const Vec3& normal, FacetOutput& out);
  int Straight(int32_t a, int32_t b, int32_t c, bool& collinear) const;
  bool CollinearBeforeRounding(int32_t a, int32_t b, int32_t c) const;
  void CutFins(FacetOutput& out);
  bool ResolveTouches(FacetOutput& out);
  void AddLoops(FacetOutput& out);
  void EmitLoops(int32_t facet, bool flipped, FacetOutput& out);
  bool TessellateUnmerged(const Vec3& normal, FacetOutput& out);
  void AddPolygon(const int32_t* ids, size_t count, FacetOutput& out) const;

  const Topology& T;
  const std::vector<OutputVertex>& Vertices;
  const std::vector<Vec3>& Positions;
  const std::vector<int32_t>& Same; // the first vertex at each output position
  const bool Triangles;
  int32_t CurrentFacet = -1;
  uint8_t CurrentFlipped = 0;
  std::vector<int32_t> LoopOffsets, LoopPoints, Loop, Tessellated;
  std::vector<int32_t> UnmergedOffsets, UnmergedPoints;
};
}

#endif
