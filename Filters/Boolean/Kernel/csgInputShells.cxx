// SPDX-License-Identifier: BSD-3-Clause
#include "csgInputShells.h"

#include "csgHomogeneous.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <tbb/concurrent_vector.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace csg
{
namespace
{
using FacetPair = std::pair<int32_t, int32_t>;

/** Some corner of facet f strictly on each side of `plane`, exactly. Facets that only touch
 * each other's plane (at a corner or along an edge) meet without crossing: two that cross
 * straddle each other's planes strictly. `onPlane`, a corner known to be on it (shared with
 * the plane's facet, -1 if none), is skipped: its side would need the exact fallback. */
bool StrictlyStraddles(const Topology& t, int32_t f, const IntPlane& plane, int32_t onPlane)
{
  bool below = false, above = false;
  for (int32_t s = t.Begin(f); s < t.End(f) && !(below && above); ++s)
  {
    if (t.FacetPoints[s] == onPlane)
    {
      continue;
    }
    const int side = Side(plane, t.GridPoints[t.FacetPoints[s]]);
    below = below || side < 0;
    above = above || side > 0;
  }
  return below && above;
}

/** How many corners f and g share, and one of them. */
int SharedCorners(const Topology& t, int32_t f, int32_t g, int32_t& corner)
{
  int shared = 0;
  for (int32_t s = t.Begin(f); s < t.End(f); ++s)
  {
    const int32_t* begin = &t.FacetPoints[t.Begin(g)];
    if (std::find(begin, begin + t.Size(g), t.FacetPoints[s]) != begin + t.Size(g))
    {
      corner = t.FacetPoints[s];
      ++shared;
    }
  }
  return shared;
}

/** A grid point in a CGAL kernel: coordinates below 2^42 are exact in doubles. */
template <class Kernel>
typename Kernel::Point_3 ToPoint(const GridPoint& p)
{
  return typename Kernel::Point_3(
    static_cast<double>(p.x[0]), static_cast<double>(p.x[1]), static_cast<double>(p.x[2]));
}

Int512 Dot(const Int512 (&line)[3], const GridPoint& a, const GridPoint& b)
{
  Int512 dot = 0;
  for (int i = 0; i < 3; ++i)
  {
    dot += line[i] * Int512(a.x[i] - b.x[i]);
  }
  return dot;
}

/**
 * Facet f has corner p on `other` and straddles it strictly: it meets the plane along a
 * segment from p to q, which leaves p along +line or -line (the planes' common direction).
 * That sign: q is a corner on the plane, or on the edge a -> b crossing it, where
 * (q - p) (s_a - s_b) = s_a (b - p) - s_b (a - p) along the line, s the plane's values.
 */
int Leaving(const Topology& t, int32_t f, int32_t p, const IntPlane& other, const Int512 (&line)[3])
{
  const GridPoint& P = t.GridPoints[p];
  for (int32_t s = t.Begin(f); s < t.End(f); ++s)
  {
    const int32_t v = t.FacetPoints[s];
    if (v != p && Side(other, t.GridPoints[v]) == 0)
    {
      return Sign(Dot(line, t.GridPoints[v], P));
    }
  }
  for (int32_t s = t.Begin(f); s < t.End(f); ++s)
  {
    const GridPoint &a = t.GridPoints[t.FacetPoints[s]], &b = t.GridPoints[t.SlotEnd(f, s)];
    const Int128 sa = other.Eval(a), sb = other.Eval(b);
    if ((sa > 0 && sb < 0) || (sa < 0 && sb > 0))
    {
      return Sign(Wide(sa) * Dot(line, b, P) - Wide(sb) * Dot(line, a, P)) * Sign(sa - sb);
    }
  }
  return 0;
}

/** f and g share only corner p and strictly straddle each other's planes: do they leave p
 * the same way along their planes' line? */
bool CrossFromCorner(const Topology& t, int32_t f, int32_t g, int32_t p)
{
  if (t.Size(f) == 3 && t.Size(g) == 3)
  {
    // Triangles (p, a, b) and (p, c, d): c -> d crosses f's plane at q on the planes' line,
    // either in the angle a p b (f's way from p) or in the opposite one. The line through p
    // along b - a parts them, and the plane through it and c tells which: q is on d's side of
    // it, a on the angle's. Neither is on it: a and b are off g's plane, p off c -> d.
    auto others = [&](int32_t h, GridPoint& u, GridPoint& v) {
      const int32_t* corners = &t.FacetPoints[t.Begin(h)];
      const int32_t s =
        t.Begin(h) + static_cast<int32_t>(std::find(corners, corners + 3, p) - corners);
      u = t.GridPoints[t.SlotEnd(h, s)];
      v = t.GridPoints[t.SlotEnd(h, s + 1 < t.End(h) ? s + 1 : t.Begin(h))];
    };
    GridPoint a, b, c, d;
    others(f, a, b);
    others(g, c, d);
    using Filtered = CGAL::Exact_predicates_inexact_constructions_kernel;
    GridPoint e = t.GridPoints[p]; // p + b - a
    for (int i = 0; i < 3; ++i)
    {
      e.x[i] += b.x[i] - a.x[i];
    }
    const Filtered::Point_3 P = ToPoint<Filtered>(t.GridPoints[p]), E = ToPoint<Filtered>(e),
                            C = ToPoint<Filtered>(c);
    return CGAL::orientation(P, E, C, ToPoint<Filtered>(d)) ==
      CGAL::orientation(P, E, C, ToPoint<Filtered>(a));
  }
  const IntPlane &a = t.IntPlanes[f], &b = t.IntPlanes[g];
  const Int512 line[3] = { Wide(a.n[1]) * Wide(b.n[2]) - Wide(a.n[2]) * Wide(b.n[1]),
    Wide(a.n[2]) * Wide(b.n[0]) - Wide(a.n[0]) * Wide(b.n[2]),
    Wide(a.n[0]) * Wide(b.n[1]) - Wide(a.n[1]) * Wide(b.n[0]) };
  return Leaving(t, f, p, b, line) == Leaving(t, g, p, a, line);
}

/** The facet's fan of triangles from its first corner (it is convex and planar). */
template <class Kernel>
std::vector<typename Kernel::Triangle_3> Fan(const Topology& t, int32_t f)
{
  auto point = [&](int32_t s) { return ToPoint<Kernel>(t.GridPoints[t.FacetPoints[s]]); };
  std::vector<typename Kernel::Triangle_3> fan;
  for (int32_t s = t.Begin(f) + 1; s + 1 < t.End(f); ++s)
  {
    fan.emplace_back(point(t.Begin(f)), point(s), point(s + 1));
  }
  return fan;
}

/** Do the facets' interiors meet along a segment? Exact constructions: this runs only for
 * pairs that the filtered tests found touching or crossing. */
bool CrossAlongSegment(const Topology& t, int32_t f, int32_t g)
{
  using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
  const auto a = Fan<Exact>(t, f), b = Fan<Exact>(t, g);
  for (const auto& ta : a)
  {
    for (const auto& tb : b)
    {
      const auto meet = CGAL::intersection(ta, tb);
      if (meet && boost::get<Exact::Segment_3>(&*meet))
      {
        return true;
      }
    }
  }
  return false;
}

/**
 * Do facets f and g cross on the input's own coordinates (before the snap)? Two of their fan
 * triangles strictly straddle each other's planes and meet along a segment, or overlap in one
 * plane. Asked of pairs that cross on the grid only: where they do not cross before it, the
 * snap made them (two sheets of the input within a step of each other, as a rounded result's
 * slivers are).
 */
bool CrossBeforeSnap(const Topology& t, const std::vector<Mesh>& inputs, const int32_t* pointBegin,
  int32_t f, int32_t g)
{
  using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
  auto fan = [&](int32_t h) {
    auto point = [&](int32_t s) {
      const int32_t p = t.FacetPoints[s];
      const int m = t.PointMesh[p];
      const double* x = &inputs[m].Points[3 * static_cast<size_t>(p - pointBegin[m])];
      return Exact::Point_3(x[0], x[1], x[2]);
    };
    std::vector<Exact::Triangle_3> triangles;
    for (int32_t s = t.Begin(h) + 1; s + 1 < t.End(h); ++s)
    {
      triangles.emplace_back(point(t.Begin(h)), point(s), point(s + 1));
    }
    return triangles;
  };
  auto straddles = [](const Exact::Triangle_3& a, const Exact::Triangle_3& b) {
    bool below = false, above = false;
    for (int i = 0; i < 3; ++i)
    {
      const CGAL::Orientation o = CGAL::orientation(a[0], a[1], a[2], b[i]);
      below = below || o == CGAL::NEGATIVE;
      above = above || o == CGAL::POSITIVE;
    }
    return below && above;
  };
  const auto a = fan(f), b = fan(g);
  for (const auto& ta : a)
  {
    for (const auto& tb : b)
    {
      const auto meet = CGAL::intersection(ta, tb);
      if (meet &&
        ((boost::get<Exact::Segment_3>(&*meet) && straddles(ta, tb) && straddles(tb, ta)) ||
          boost::get<Exact::Triangle_3>(&*meet) || boost::get<std::vector<Exact::Point_3>>(&*meet)))
      {
        return true;
      }
    }
  }
  return false;
}

/**
 * Pairs of facets of input m that cross or may: bounds overlapping, at most one corner
 * shared (facets across an edge never cross without being coplanar), each strictly
 * straddling the other's plane. Sharing a corner, they cross (`crossings`) when they leave
 * it the same way; sharing none, they may (`candidates`) when they meet at all (filtered
 * exact predicates).
 */
void CrossingCandidates(const Topology& t, int m, tbb::concurrent_vector<FacetPair>& crossings,
  tbb::concurrent_vector<FacetPair>& candidates)
{
  using Filtered = CGAL::Exact_predicates_inexact_constructions_kernel;
  // Below this many boxes the segment tree scans them all: facets are small and many, and
  // the default (10) spends more time building the tree than it saves (2M facets: 4.2 s at
  // 10, 2.3 s at 1000, one thread).
  constexpr std::ptrdiff_t SegmentTreeCutoff = 1000;
  // Boxes in floats rounded outward (a box pair missed would be a crossing missed), each
  // with a handle to its facet's index: half the memory the segment tree sorts.
  using FacetBox = CGAL::Box_intersection_d::Box_with_handle_d<float, 3, const int32_t*>;
  const int32_t begin = t.MeshFacetBegin[m], end = t.MeshFacetBegin[m + 1];
  std::vector<int32_t> ids(end - begin);
  std::iota(ids.begin(), ids.end(), begin);
  std::vector<FacetBox> boxes;
  boxes.reserve(ids.size());
  for (const int32_t& f : ids)
  {
    const Box& b = t.FacetBounds[f];
    float lo[3], hi[3];
    for (int i = 0; i < 3; ++i)
    {
      lo[i] = static_cast<float>(b.lo[i]);
      lo[i] = lo[i] > b.lo[i] ? std::nextafter(lo[i], -HUGE_VALF) : lo[i];
      hi[i] = static_cast<float>(b.hi[i]);
      hi[i] = hi[i] < b.hi[i] ? std::nextafter(hi[i], HUGE_VALF) : hi[i];
    }
    boxes.emplace_back(lo, hi, &f);
  }
  CGAL::box_self_intersection_d<CGAL::Parallel_if_available_tag>(
    boxes.begin(), boxes.end(),
    [&](const FacetBox& x, const FacetBox& y) {
      const int32_t f = std::min(*x.handle(), *y.handle()), g = std::max(*x.handle(), *y.handle());
      int32_t corner = -1;
      const int shared = SharedCorners(t, f, g, corner);
      if (shared > 1 || !StrictlyStraddles(t, g, t.IntPlanes[f], corner) ||
        !StrictlyStraddles(t, f, t.IntPlanes[g], corner))
      {
        return;
      }
      if (shared == 1)
      {
        if (CrossFromCorner(t, f, g, corner))
        {
          crossings.push_back({ f, g });
        }
        return;
      }
      const auto fa = Fan<Filtered>(t, f), fb = Fan<Filtered>(t, g);
      if (std::any_of(fa.begin(), fa.end(), [&](const Filtered::Triangle_3& ta) {
            return std::any_of(fb.begin(), fb.end(),
              [&](const Filtered::Triangle_3& tb) { return CGAL::do_intersect(ta, tb); });
          }))
      {
        candidates.push_back({ f, g });
      }
    },
    CGAL::Box_intersection_d::Box_traits_d<FacetBox>(), SegmentTreeCutoff);
}

/** Facets connected across edges, per facet the smallest facet index of its shell. */
std::vector<int32_t> LabelShells(const Topology& t)
{
  std::vector<int32_t> parent(t.GetNumberOfFacets());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int32_t f) {
    while (parent[f] != f)
    {
      f = parent[f] = parent[parent[f]];
    }
    return f;
  };
  tbb::parallel_for(0, t.NumberOfMeshes, [&](int m) {
    for (int32_t f = t.MeshFacetBegin[m]; f < t.MeshFacetBegin[m + 1]; ++f)
    {
      for (int32_t s = t.Begin(f); s < t.End(f); ++s)
      {
        const int32_t g = t.FacetNeighbors[s];
        if (g >= 0)
        {
          const int32_t a = root(f), b = root(g);
          parent[std::max(a, b)] = std::min(a, b);
        }
      }
    }
  });
  for (int32_t f = 0; f < t.GetNumberOfFacets(); ++f)
  {
    parent[f] = root(f);
  }
  return parent;
}

/** The sign of the shell's volume: six times it, as a sum of exact determinants. */
int VolumeSign(const Topology& t, const int32_t* first, const int32_t* last)
{
  const GridPoint& o = t.GridPoints[t.FacetPoints[t.Begin(*first)]];
  auto from = [&](
                int32_t s, int i) { return Int128(t.GridPoints[t.FacetPoints[s]].x[i] - o.x[i]); };
  Int512 volume = 0;
  for (const int32_t* f = first; f != last; ++f)
  {
    const int32_t a = t.Begin(*f);
    for (int32_t b = a + 1; b + 1 < t.End(*f); ++b)
    {
      // Differences below 2^41: each product below 2^123, the determinant below 2^126.
      const int32_t c = b + 1;
      volume += Wide(from(a, 0) * (from(b, 1) * from(c, 2) - from(b, 2) * from(c, 1)) +
        from(a, 1) * (from(b, 2) * from(c, 0) - from(b, 0) * from(c, 2)) +
        from(a, 2) * (from(b, 0) * from(c, 1) - from(b, 1) * from(c, 0)));
    }
  }
  return Sign(volume);
}
}

InputShells ClassifyShells(
  const Topology& t, const std::vector<Mesh>& inputs, const std::vector<uint8_t>& unsearched)
{
  InputShells result;
  const int32_t facets = t.GetNumberOfFacets();

  tbb::concurrent_vector<FacetPair> crossings, candidates;
  tbb::parallel_for(0, t.NumberOfMeshes, [&](int m) {
    if (m >= static_cast<int>(unsearched.size()) || !unsearched[m])
    {
      CrossingCandidates(t, m, crossings, candidates);
    }
  });
  // Exact constructions where no pair sharing a corner settled it.
  std::vector<uint8_t> along(candidates.size());
  tbb::parallel_for(size_t(0), candidates.size(),
    [&](size_t k) { along[k] = CrossAlongSegment(t, candidates[k].first, candidates[k].second); });
  for (size_t k = 0; k < candidates.size(); ++k)
  {
    if (along[k])
    {
      crossings.push_back(candidates[k]);
    }
  }
  // In facet order, whatever the threads: the first pair that crosses before the snap too is
  // refused; the others are the snap's, counted.
  std::vector<FacetPair> pairs(crossings.begin(), crossings.end());
  std::sort(pairs.begin(), pairs.end());
  std::vector<int32_t> pointBegin(inputs.size() + 1, 0);
  for (size_t m = 0; m < inputs.size(); ++m)
  {
    pointBegin[m + 1] = pointBegin[m] + static_cast<int32_t>(inputs[m].GetNumberOfPoints());
  }
  const std::vector<int32_t> shellOf = LabelShells(t);
  result.CrossingShells.assign(t.NumberOfMeshes, 0);
  bool shellsCross = false;
  for (const FacetPair& pair : pairs)
  {
    if (!CrossBeforeSnap(t, inputs, pointBegin.data(), pair.first, pair.second))
    {
      ++result.SnapCrossings;
    }
    else if (shellOf[pair.first] != shellOf[pair.second])
    {
      result.CrossingShells[t.FacetMesh[pair.first]] = 1;
      shellsCross = true;
    }
    else
    {
      result.Error = "input " + std::to_string(t.FacetMesh[pair.first]) +
        " crosses itself: its cells " + std::to_string(t.FacetInputCell[pair.first]) + " and " +
        std::to_string(t.FacetInputCell[pair.second]) +
        " cross (the exact kernel takes inputs whose facets meet only along shared edges, or " +
        "whose shells cross only each other)";
      return result;
    }
  }
  if (shellsCross)
  {
    // The caller splits those inputs into their shells (SplitCrossingShells).
    result.ShellOf = shellOf;
    result.ShellSign.assign(facets, 0);
    std::vector<std::vector<int32_t>> members(facets);
    for (int32_t f = 0; f < facets; ++f)
    {
      if (result.CrossingShells[t.FacetMesh[f]])
      {
        members[shellOf[f]].push_back(f);
      }
    }
    tbb::parallel_for(int32_t(0), facets, [&](int32_t root) {
      if (!members[root].empty())
      {
        result.ShellSign[root] = static_cast<int8_t>(
          VolumeSign(t, members[root].data(), members[root].data() + members[root].size()));
      }
    });
    return result;
  }

  // The facets grouped by shell (a counting sort on the roots): shell k is
  // order[shellBegin[k], shellBegin[k + 1]), its root roots[k].
  std::vector<int32_t> roots, rank(facets, -1);
  for (int32_t f = 0; f < facets; ++f)
  {
    if (shellOf[f] == f)
    {
      rank[f] = static_cast<int32_t>(roots.size());
      roots.push_back(f);
    }
  }
  std::vector<int32_t> shellBegin(roots.size() + 1, 0), order(facets);
  for (int32_t f = 0; f < facets; ++f)
  {
    ++shellBegin[rank[shellOf[f]] + 1];
  }
  std::partial_sum(shellBegin.begin(), shellBegin.end(), shellBegin.begin());
  {
    std::vector<int32_t> next(shellBegin.begin(), shellBegin.end() - 1);
    for (int32_t f = 0; f < facets; ++f)
    {
      order[next[rank[shellOf[f]]]++] = f;
    }
  }
  std::vector<uint8_t> keep(roots.size(), 1);
  tbb::enumerable_thread_specific<std::vector<int32_t>> cornerLists;
  tbb::parallel_for(size_t(0), roots.size(), [&](size_t k) {
    const int32_t shell = roots[k];
    const int m = t.FacetMesh[shell];
    const int32_t *first = order.data() + shellBegin[k], *last = order.data() + shellBegin[k + 1];
    const int sign = VolumeSign(t, first, last);
    const bool alone = t.MeshFacetBegin[m + 1] - t.MeshFacetBegin[m] == last - first;
    // The winding of the input's other shells, constant where the shell touches none: a
    // probe at each of its corners, which stays put while the input moves (no tie with its
    // planes).
    std::vector<int32_t>& corners = cornerLists.local();
    corners.clear();
    for (const int32_t* f = first; f != last && !alone; ++f)
    {
      corners.insert(
        corners.end(), t.FacetPoints.begin() + t.Begin(*f), t.FacetPoints.begin() + t.End(*f));
    }
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    bool constant = true;
    int other = 0;
    for (size_t i = 0; i < corners.size() && constant; ++i)
    {
      ImplicitPoint probe;
      probe.P = t.GridPoints[corners[i]];
      const int w = t.Winding.At(t, m, probe, t.Points[corners[i]], &shellOf, shell);
      constant = i == 0 || w == other;
      other = w;
    }
    // Behind the shell's facets the winding is other + 1 for an outward shell, other for an
    // inside-out one; the shell bounds the positive region where that is 1.
    keep[k] = !constant || (sign != 0 && other + (sign > 0) == 1);
  });
  result.KeptFacet.resize(facets);
  for (int32_t f = 0; f < facets; ++f)
  {
    result.KeptFacet[f] = keep[rank[shellOf[f]]];
  }
  result.Dropped = std::count(keep.begin(), keep.end(), uint8_t(0));
  for (int m = 0; m < t.NumberOfMeshes && result.Dropped > 0; ++m)
  {
    if (std::none_of(result.KeptFacet.begin() + t.MeshFacetBegin[m],
          result.KeptFacet.begin() + t.MeshFacetBegin[m + 1], [](uint8_t k) { return k; }))
    {
      result.Error = "input " + std::to_string(m) +
        " bounds nothing by the positive winding rule (inside out, or shells of no volume)";
      return result;
    }
  }
  return result;
}

std::vector<Mesh> KeptInputs(
  const Topology& t, const InputShells& shells, std::vector<std::vector<int64_t>>& cells)
{
  std::vector<Mesh> inputs(t.NumberOfMeshes);
  cells.assign(t.NumberOfMeshes, {});
  std::vector<int64_t> id(t.Points.size(), -1);
  for (int m = 0; m < t.NumberOfMeshes; ++m)
  {
    for (int32_t f = t.MeshFacetBegin[m]; f < t.MeshFacetBegin[m + 1]; ++f)
    {
      if (!shells.KeptFacet[f])
      {
        continue;
      }
      for (int32_t s = t.Begin(f); s < t.End(f); ++s)
      {
        const int32_t p = t.FacetPoints[s];
        if (id[p] < 0)
        {
          const Vec3& x = t.OriginalPoints[p];
          id[p] = inputs[m].AddPoint(x.x, x.y, x.z);
        }
        inputs[m].FacetVertices.push_back(id[p]);
      }
      inputs[m].FacetOffsets.push_back(static_cast<int64_t>(inputs[m].FacetVertices.size()));
      cells[m].push_back(t.FacetInputCell[f]);
    }
  }
  return inputs;
}
}
