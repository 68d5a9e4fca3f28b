// SPDX-License-Identifier: BSD-3-Clause
#include "csgSheetCrossings.h"

#include "csgCoplanarPredicates.h"
#include "csgVertexClassification.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>
#include <utility>

namespace csg
{
namespace
{
struct LatticeHash
{
  size_t operator()(const LatticePoint& p) const
  {
    uint64_t h = 0;
    for (int64_t c : p)
    {
      h = (h ^ (static_cast<uint64_t>(c) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2))) *
        0xbf58476d1ce4e5b9ull;
    }
    return static_cast<size_t>(h);
  }
};

using Edge = std::pair<int64_t, int64_t>; // point ids, the smaller first

/** Per edge, the walks from its smaller to its larger point minus the reverse ones. */
using NetWalks = std::map<Edge, int64_t>;

void AddWalks(const OutputPolygons& polygons, int64_t k, NetWalks& net)
{
  const int64_t begin = polygons.Offsets[k], end = polygons.Offsets[k + 1];
  for (int64_t c = begin; c < end; ++c)
  {
    const int64_t a = polygons.Ids[c], b = polygons.Ids[c + 1 < end ? c + 1 : begin];
    if (a != b) // a split at an end of the edge walks nothing
    {
      net[std::minmax(a, b)] += a < b ? 1 : -1;
    }
  }
}

/** The net walks as closed loops that visit no point twice. */
std::vector<std::vector<int64_t>> SimpleLoops(const NetWalks& net)
{
  // Each point has as many walks in as out, so a path can always go on; where it comes back
  // to a point on it, the loop since is cut off.
  std::multimap<int64_t, int64_t> out;
  for (const auto& [edge, count] : net)
  {
    for (int64_t n = 0; n < std::abs(count); ++n)
    {
      out.emplace(count > 0 ? edge.first : edge.second, count > 0 ? edge.second : edge.first);
    }
  }
  std::vector<std::vector<int64_t>> loops;
  std::vector<int64_t> path;
  std::unordered_map<int64_t, size_t> onPath;
  while (!out.empty())
  {
    if (path.empty())
    {
      path.push_back(out.begin()->first);
      onPath[path.back()] = 0;
    }
    const auto next = out.find(path.back());
    const int64_t to = next->second;
    out.erase(next);
    const auto found = onPath.find(to);
    if (found == onPath.end())
    {
      onPath[to] = path.size();
      path.push_back(to);
      continue;
    }
    loops.emplace_back(path.begin() + static_cast<std::ptrdiff_t>(found->second), path.end());
    for (size_t i = found->second + 1; i < path.size(); ++i)
    {
      onPath.erase(path[i]);
    }
    path.resize(found->second + 1);
    if (path.size() == 1 && out.find(path.back()) == out.end())
    {
      onPath.clear();
      path.clear();
    }
  }
  return loops;
}

class Splitter
{
public:
  Splitter(const Topology& t, const OutputVertexOf& vertexOf, OutputPolygons& polygons,
    std::vector<Vec3>& newSteps)
    : T(t)
    , VertexOf(vertexOf)
    , Polygons(polygons)
    , NewSteps(newSteps)
  {
    const size_t points = polygons.Points.size() / 3;
    this->Positions.reserve(points);
    for (size_t k = 0; k < points; ++k)
    {
      this->Positions.push_back(ToLattice(vertexOf(static_cast<int64_t>(k)).Position));
    }
  }

  void Group(const std::vector<int64_t>& members)
  {
    const IntPlane& plane = this->T.IntPlanes[this->Polygons.Facet[members.front()]];
    this->Axis = DominantAxis(plane);
    this->Exact.clear();
    std::vector<Edge> edges;
    for (const std::vector<int64_t>& walk : SheetBoundary(this->Polygons, members))
    {
      for (size_t c = 0; c < walk.size(); ++c)
      {
        edges.push_back(std::minmax(walk[c], walk[(c + 1) % walk.size()]));
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    // Swept along the projection's first coordinate; boxes widened by the rounding (one unit).
    const int u = (this->Axis + 1) % 3, v = (this->Axis + 2) % 3;
    auto low = [&](const Edge& e, int i) {
      return std::min(this->Positions[e.first][i], this->Positions[e.second][i]) - 1;
    };
    auto high = [&](const Edge& e, int i) {
      return std::max(this->Positions[e.first][i], this->Positions[e.second][i]) + 1;
    };
    std::sort(edges.begin(), edges.end(),
      [&](const Edge& a, const Edge& b) { return low(a, u) < low(b, u); });
    for (size_t i = 0; i < edges.size(); ++i)
    {
      for (size_t j = i + 1; j < edges.size() && low(edges[j], u) <= high(edges[i], u); ++j)
      {
        if (low(edges[j], v) <= high(edges[i], v) && low(edges[i], v) <= high(edges[j], v))
        {
          this->Meet(plane, edges[i], edges[j]);
        }
      }
    }
  }

  /** Every polygon with the split edges' points inserted in order; returns which ones now
   * visit a point twice. */
  std::vector<uint8_t> Apply()
  {
    for (auto& [edge, points] : this->Splits)
    {
      const LatticePoint& a = this->Positions[edge.first];
      const LatticePoint& b = this->Positions[edge.second];
      auto along = [&](int64_t p) {
        Int128 dot = 0;
        for (int i = 0; i < 3; ++i)
        {
          dot += static_cast<Int128>(this->Positions[p][i] - a[i]) * (b[i] - a[i]);
        }
        return dot;
      };
      std::sort(
        points.begin(), points.end(), [&](int64_t p, int64_t q) { return along(p) < along(q); });
      points.erase(std::unique(points.begin(), points.end()), points.end());
    }
    OutputPolygons& p = this->Polygons;
    std::vector<int64_t> offsets{ 0 }, ids;
    ids.reserve(p.Ids.size());
    std::vector<uint8_t> repeated(p.Facet.size(), 0);
    for (size_t k = 0; k + 1 < p.Offsets.size(); ++k)
    {
      const int64_t begin = p.Offsets[k], end = p.Offsets[k + 1];
      bool split = false;
      for (int64_t c = begin; c < end; ++c)
      {
        const int64_t a = p.Ids[c], b = p.Ids[c + 1 < end ? c + 1 : begin];
        ids.push_back(a);
        const auto found = this->Splits.find(std::minmax(a, b));
        if (found != this->Splits.end())
        {
          split = true;
          const std::vector<int64_t>& inside = found->second;
          if (a < b)
          {
            ids.insert(ids.end(), inside.begin(), inside.end());
          }
          else
          {
            ids.insert(ids.end(), inside.rbegin(), inside.rend());
          }
        }
      }
      offsets.push_back(static_cast<int64_t>(ids.size()));
      if (split)
      {
        std::vector<int64_t> corners(ids.begin() + offsets[k], ids.end());
        std::sort(corners.begin(), corners.end());
        repeated[k] = std::adjacent_find(corners.begin(), corners.end()) != corners.end();
      }
    }
    p.Offsets = std::move(offsets);
    p.Ids = std::move(ids);
    return repeated;
  }

private:
  const ImplicitPoint& ExactPoint(int64_t id)
  {
    auto found = this->Exact.find(id);
    if (found == this->Exact.end())
    {
      found = this->Exact.emplace(id, ExactVertex(this->T, this->VertexOf(id))).first;
    }
    return found->second;
  }

  /** Orientation of a, b, c in the plane's projection: the lattice positions settle it where
   * their cross product exceeds what rounding (half a unit a coordinate) can move. */
  int Orient(int64_t a, int64_t b, int64_t c)
  {
    const int rounded =
      RoundedOrientation(this->Positions[a], this->Positions[b], this->Positions[c], this->Axis);
    return rounded != 0
      ? rounded
      : Orientation(this->ExactPoint(a), this->ExactPoint(b), this->ExactPoint(c), this->Axis);
  }

  /** Whether p, on the line through a and b, lies between them: rounding each coordinate to
   * the lattice keeps the order of points along a line. */
  bool Between(int64_t a, int64_t b, int64_t p) const
  {
    for (int i = 0; i < 3; ++i)
    {
      const int64_t x = this->Positions[p][i];
      if (x < std::min(this->Positions[a][i], this->Positions[b][i]) ||
        x > std::max(this->Positions[a][i], this->Positions[b][i]))
      {
        return false;
      }
    }
    return p != a && p != b;
  }

  void Meet(const IntPlane& plane, const Edge& e, const Edge& f)
  {
    const auto [a, b] = e;
    const auto [c, d] = f;
    const int oc = c == a || c == b ? 0 : this->Orient(a, b, c);
    const int od = d == a || d == b ? 0 : this->Orient(a, b, d);
    const int oa = a == c || a == d ? 0 : this->Orient(c, d, a);
    const int ob = b == c || b == d ? 0 : this->Orient(c, d, b);
    // A corner of one inside the other (collinear overlaps included).
    for (const auto& [edge, p, o] : { std::make_tuple(e, c, oc), std::make_tuple(e, d, od),
           std::make_tuple(f, a, oa), std::make_tuple(f, b, ob) })
    {
      if (o == 0 && this->Between(edge.first, edge.second, p))
      {
        this->Splits[edge].push_back(p);
      }
    }
    if (oc * od < 0 && oa * ob < 0)
    {
      const int64_t x = this->PointAt(RoundedCrossing(
        this->ExactPoint(a), this->ExactPoint(b), this->ExactPoint(c), this->ExactPoint(d), plane));
      this->Splits[e].push_back(x);
      this->Splits[f].push_back(x);
    }
  }

  /** The point at a crossing's position: the one already there (one point a position), or a
   * new one. */
  int64_t PointAt(const Vec3& steps)
  {
    if (this->Ids.empty())
    {
      for (size_t k = 0; k < this->Positions.size(); ++k)
      {
        this->Ids.emplace(this->Positions[k], static_cast<int64_t>(k));
      }
    }
    const LatticePoint position = ToLattice(steps);
    const auto found = this->Ids.find(position);
    if (found != this->Ids.end())
    {
      return found->second;
    }
    const int64_t id = static_cast<int64_t>(this->Positions.size());
    const double numerator[3] = { steps.x, steps.y, steps.z };
    const Vec3 world = this->T.Grid.ToWorld(numerator, 1.0);
    this->Polygons.Points.insert(this->Polygons.Points.end(), { world.x, world.y, world.z });
    this->NewSteps.push_back(steps);
    this->Positions.push_back(position);
    this->Ids.emplace(position, id);
    return id;
  }

  const Topology& T;
  const OutputVertexOf& VertexOf;
  OutputPolygons& Polygons;
  std::vector<Vec3>& NewSteps;
  std::vector<LatticePoint> Positions; // every point's, new ones too
  std::unordered_map<LatticePoint, int64_t, LatticeHash>
    Ids;                                            // by position, once a crossing needs it
  std::unordered_map<int64_t, ImplicitPoint> Exact; // of the group's points, as needed
  std::map<Edge, std::vector<int64_t>> Splits;      // points strictly inside each edge
  int Axis = 0;
};
}

std::vector<uint8_t> SplitSheetCrossings(const Topology& topology,
  const std::vector<std::vector<int64_t>>& groups, const OutputVertexOf& vertexOf,
  OutputPolygons& polygons, std::vector<Vec3>& newSteps)
{
  Splitter splitter(topology, vertexOf, polygons, newSteps);
  for (const std::vector<int64_t>& members : groups)
  {
    if (!members.empty())
    {
      splitter.Group(members);
    }
  }
  return splitter.Apply();
}

std::vector<std::vector<int64_t>> SheetBoundary(
  const OutputPolygons& polygons, const std::vector<int64_t>& members)
{
  NetWalks net;
  for (int64_t k : members)
  {
    AddWalks(polygons, k, net);
  }
  return SimpleLoops(net);
}

std::vector<std::vector<int64_t>> SimpleParts(const OutputPolygons& polygons, int64_t k)
{
  NetWalks net;
  AddWalks(polygons, k, net);
  return SimpleLoops(net);
}
}
