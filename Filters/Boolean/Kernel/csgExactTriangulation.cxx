// SPDX-License-Identifier: BSD-3-Clause
#include "csgExactTriangulation.h"

#include "csgHomogeneous.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <climits>
#include <cmath>
#include <deque>
#include <unordered_map>

namespace csg
{
namespace
{
/** The triangulation over points with the coordinates of `Kernel`; vertices carry their
 * point's id, faces their winding number (INT_MIN until counted). A corner of one loop on
 * another's edge splits the constraint; a proper crossing throws. */
template <class Kernel>
using TriangulationOf = CGAL::Constrained_Delaunay_triangulation_2<Kernel,
  CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_with_info_2<int32_t, Kernel>,
    CGAL::Triangulation_face_base_with_info_2<int, Kernel,
      CGAL::Constrained_triangulation_face_base_2<Kernel>>>,
  CGAL::No_constraint_intersection_requiring_constructions_tag>;

/** Rounded positions: lattice points, exact in doubles; the predicates are exact. */
using RoundedKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
/** The vertices' exact points, as rationals. */
using ExactKernel = CGAL::Simple_cartesian<CGAL::Gmpq>;

uint64_t EdgeKey(int32_t a, int32_t b)
{
  return static_cast<uint64_t>(static_cast<uint32_t>(std::min(a, b))) << 32 |
    static_cast<uint32_t>(std::max(a, b));
}

template <class Triangulation>
class Winding
{
  using Vertex = typename Triangulation::Vertex_handle;

public:
  /** Net walks a -> b of the loops (minus b -> a), along the triangulation's edges; false
   * where those are several (points of other loops on it). */
  bool Add(const Triangulation& t, Vertex from, Vertex to, int count)
  {
    const bool direct = t.is_edge(from, to);
    // A constraint split at vertices on it runs along several edges: follow them to `to`.
    while (from != to)
    {
      Vertex next = to;
      if (!t.is_edge(from, to))
      {
        auto around = t.incident_vertices(from), end = around;
        do
        {
          if (!t.is_infinite(around) &&
            t.orientation(from->point(), around->point(), to->point()) == CGAL::COLLINEAR &&
            CGAL::collinear_are_ordered_along_line(from->point(), around->point(), to->point()))
          {
            next = around;
            break;
          }
        } while (++around != end);
      }
      this->Net[EdgeKey(from->info(), next->info())] +=
        from->info() < next->info() ? count : -count;
      from = next;
    }
    return direct;
  }

  /** The walks a -> b, net. */
  int Across(int32_t a, int32_t b) const
  {
    const auto found = this->Net.find(EdgeKey(a, b));
    return found == this->Net.end() ? 0 : (a < b ? found->second : -found->second);
  }

private:
  std::unordered_map<uint64_t, int> Net;
};

/** Projected along the normal's largest coordinate, so that counter-clockwise around the
 * normal is counter-clockwise in the plane: the coordinates kept, in order. */
std::pair<int, int> Projection(const Vec3& normal)
{
  const double n[3] = { normal.x, normal.y, normal.z };
  const int axis = std::fabs(n[0]) >= std::fabs(n[1]) && std::fabs(n[0]) >= std::fabs(n[2])
    ? 0
    : (std::fabs(n[1]) >= std::fabs(n[2]) ? 1 : 2);
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  if (n[axis] < 0)
  {
    std::swap(u, v);
  }
  return { u, v };
}

/** TriangulateWinding with the points `point(id)` of the kernel's type. */
template <class Kernel, class Point>
bool Triangulate(const std::vector<int32_t>& loopOffsets, const std::vector<int32_t>& loopPoints,
  Point&& point, bool splits, bool negatives, bool negative, std::vector<int32_t>& triangles)
{
  using Triangulation = TriangulationOf<Kernel>;
  using Vertex = typename Triangulation::Vertex_handle;
  using Face = typename Triangulation::Face_handle;
  Triangulation t;
  std::unordered_map<int32_t, Vertex> vertices;
  for (int32_t id : loopPoints)
  {
    if (vertices.count(id) == 0)
    {
      const size_t before = t.number_of_vertices();
      const Vertex vertex = t.insert(point(id));
      if (t.number_of_vertices() == before)
      {
        if (!splits)
        {
          return false; // another id at this position
        }
        // Exact points that are one (vertices apart only by the perturbation) are one vertex.
        vertices.emplace(id, vertex);
        continue;
      }
      vertex->info() = id;
      vertices.emplace(id, vertex);
    }
  }
  if (t.dimension() < 2)
  {
    // All points on one line (no faces): on the exact points, closed loops bound nothing;
    // on rounded positions, rounding may have flattened them.
    return splits;
  }
  Winding<Triangulation> winding;
  try
  {
    for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
    {
      for (int32_t c = loopOffsets[l]; c < loopOffsets[l + 1]; ++c)
      {
        const int32_t a = loopPoints[c];
        const int32_t b = loopPoints[c + 1 < loopOffsets[l + 1] ? c + 1 : loopOffsets[l]];
        if (vertices[a] != vertices[b])
        {
          t.insert_constraint(vertices[a], vertices[b]);
        }
      }
    }
    for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
    {
      for (int32_t c = loopOffsets[l]; c < loopOffsets[l + 1]; ++c)
      {
        const int32_t a = loopPoints[c];
        const int32_t b = loopPoints[c + 1 < loopOffsets[l + 1] ? c + 1 : loopOffsets[l]];
        if (vertices[a] != vertices[b])
        {
          if (!winding.Add(t, vertices[a], vertices[b], 1) && !splits)
          {
            return false;
          }
        }
      }
    }
  }
  catch (const typename Triangulation::Intersection_of_constraints_exception&)
  {
    return false;
  }
  // From the outside (0) inwards: the loops' net walks a -> b along an edge, with this face on
  // its left, are how much more the loops wind here than across it.
  for (auto f = t.all_faces_begin(); f != t.all_faces_end(); ++f)
  {
    f->info() = INT_MIN;
  }
  std::deque<Face> queue;
  auto around = t.incident_faces(t.infinite_vertex()), end = around;
  do
  {
    around->info() = 0;
    queue.push_back(around);
  } while (++around != end);
  while (!queue.empty())
  {
    const Face f = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i)
    {
      const Face g = f->neighbor(i);
      const Vertex a = f->vertex(Triangulation::ccw(i)), b = f->vertex(Triangulation::cw(i));
      const int across =
        t.is_infinite(a) || t.is_infinite(b) ? 0 : f->info() - winding.Across(a->info(), b->info());
      if (g->info() == INT_MIN)
      {
        g->info() = across;
        queue.push_back(g);
      }
      else if (g->info() != across)
      {
        return false; // the loops do not close
      }
    }
  }
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
  {
    if (f->info() < -1 || f->info() > 1 || (!negatives && f->info() < 0))
    {
      return false; // loops overlap, or rounding turned one around
    }
  }
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
  {
    if (negative ? f->info() < 0 : f->info() > 0)
    {
      triangles.insert(
        triangles.end(), { f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info() });
    }
  }
  return true;
}
}

bool TriangulateWinding(const std::vector<int32_t>& loopOffsets,
  const std::vector<int32_t>& loopPoints, const Vec3* positions, const Vec3& normal, bool negatives,
  bool negative, std::vector<int32_t>& triangles)
{
  const std::pair<int, int> projection = Projection(normal);
  const int u = projection.first, v = projection.second;
  return Triangulate<RoundedKernel>(
    loopOffsets, loopPoints,
    [&](int32_t id) { return RoundedKernel::Point_2(positions[id][u], positions[id][v]); }, false,
    negatives, negative, triangles);
}

bool TriangulateWindingExactly(const std::vector<int32_t>& loopOffsets,
  const std::vector<int32_t>& loopPoints, const std::function<ImplicitPoint(int32_t)>& vertex,
  const Vec3& normal, bool negatives, bool negative, std::vector<int32_t>& triangles)
{
  const std::pair<int, int> projection = Projection(normal);
  const int u = projection.first, v = projection.second;
  auto rational = [](const Int512& x) { return CGAL::Gmpz(x.str()); };
  return Triangulate<ExactKernel>(
    loopOffsets, loopPoints,
    [&](int32_t id) {
      Int512 h[4];
      ExactHomogeneous(vertex(id), h);
      const CGAL::Gmpz w = rational(h[3]);
      return ExactKernel::Point_2(CGAL::Gmpq(rational(h[u]), w), CGAL::Gmpq(rational(h[v]), w));
    },
    true, negatives, negative, triangles);
}
}
