// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADPlanar.h"

#include "csgExactTriangulation.h"
#include "csgPrimitiveTessellation.h"
#include "csgTreeToMesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace csg
{
namespace openscad
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// Clipper computes on integers: coordinates are scaled by a power of two that puts the largest
// one near 2^ClipperBits, the grid OpenSCAD's own Clipper calls snap to being as fine (its
// getScalePow2). Well inside Clipper's 62-bit range, so that its products stay exact.
constexpr int ClipperBits = 40;

double ClipperScale(const std::vector<const Planar*>& shapes)
{
  double largest = 0;
  for (const Planar* s : shapes)
  {
    for (const auto& outline : s->Outlines)
    {
      for (const Point2& p : outline)
      {
        largest = std::max({ largest, std::fabs(p[0]), std::fabs(p[1]) });
      }
    }
  }
  int exponent = 0;
  std::frexp(largest > 0 ? largest : 1, &exponent);
  return std::ldexp(1.0, ClipperBits - exponent);
}

ClipperLib::Paths ToClipper(const Planar& shape, double scale)
{
  ClipperLib::Paths paths;
  for (const auto& outline : shape.Outlines)
  {
    ClipperLib::Path path;
    for (const Point2& p : outline)
    {
      path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(p[0] * scale)),
        static_cast<ClipperLib::cInt>(std::llround(p[1] * scale)));
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

Planar FromClipper(const ClipperLib::Paths& paths, double scale)
{
  Planar shape;
  for (const auto& path : paths)
  {
    if (path.size() < 3)
    {
      continue;
    }
    std::vector<Point2>& outline = shape.Outlines.emplace_back();
    for (const auto& p : path)
    {
      outline.push_back({ double(p.X) / scale, double(p.Y) / scale });
    }
  }
  return shape;
}

/** The region of `shape`'s outlines under the fill rule, as Clipper's clean outlines: strictly
 * simple, so that no corner lies on another outline's edge, which the exact triangulation of
 * the caps refuses (it would need the corner on the edge). */
Planar Sanitize(const Planar& shape, ClipperLib::PolyFillType fill)
{
  const double scale = ClipperScale({ &shape });
  ClipperLib::Clipper clipper;
  clipper.StrictlySimple(true);
  clipper.AddPaths(ToClipper(shape, scale), ClipperLib::ptSubject, true);
  ClipperLib::Paths out;
  clipper.Execute(ClipperLib::ctUnion, out, fill, fill);
  return FromClipper(out, scale);
}

Point2 Apply(const double m[12], double x, double y)
{
  return { m[0] * x + m[1] * y + m[3], m[4] * x + m[5] * y + m[7] };
}
}

Planar Square(const Arguments& args, const double transform[12])
{
  double size[2] = { 1, 1 };
  if (const Value* s = args.Get("size", 0))
  {
    if (s->Type == Value::Kind::Number)
    {
      size[0] = size[1] = s->Number;
    }
    else if (s->Type == Value::Kind::Vector && s->Items.size() == 2 &&
      s->Items[0].Type == Value::Kind::Number && s->Items[1].Type == Value::Kind::Number)
    {
      size[0] = s->Items[0].Number;
      size[1] = s->Items[1].Number;
    }
    else
    {
      args.Wrong(*s, "size", "a number or [x, y]");
    }
  }
  Planar shape;
  if (!(size[0] > 0 && size[1] > 0 && std::isfinite(size[0]) && std::isfinite(size[1])))
  {
    return shape; // OpenSCAD: empty
  }
  const bool center = args.Flag("center", 1);
  const double x0 = center ? -size[0] / 2 : 0, y0 = center ? -size[1] / 2 : 0;
  shape.Outlines.push_back({ Apply(transform, x0, y0), Apply(transform, x0 + size[0], y0),
    Apply(transform, x0 + size[0], y0 + size[1]), Apply(transform, x0, y0 + size[1]) });
  return Sanitize(shape, ClipperLib::pftNonZero);
}

Planar Circle(const Arguments& args, const OpenSCADFacets& facets, const double transform[12])
{
  const double diameter = args.Number("d", -1, std::numeric_limits<double>::quiet_NaN());
  const double r = std::isnan(diameter) ? args.Number("r", 0, 1) : diameter / 2;
  Planar shape;
  if (!(r > 0 && std::isfinite(r)))
  {
    return shape;
  }
  const int n = CircleSegments(r, OpenSCADTessellation(facets));
  std::vector<Point2>& outline = shape.Outlines.emplace_back();
  for (int k = 0; k < n; ++k)
  {
    const double a = 2 * Pi * k / n;
    outline.push_back(Apply(transform, r * std::cos(a), r * std::sin(a)));
  }
  return Sanitize(shape, ClipperLib::pftNonZero);
}

Planar Polygon(const Arguments& args, const double transform[12])
{
  std::vector<Point2> points;
  const Value* given = args.Get("points", 0);
  if (!given)
  {
    return {};
  }
  if (given->Type != Value::Kind::Vector)
  {
    args.Wrong(*given, "points", "a vector of [x, y]");
  }
  for (const Value& p : given->Items)
  {
    if (p.Type != Value::Kind::Vector || p.Items.size() < 2 ||
      p.Items[0].Type != Value::Kind::Number || p.Items[1].Type != Value::Kind::Number ||
      !std::isfinite(p.Items[0].Number) || !std::isfinite(p.Items[1].Number))
    {
      args.Wrong(p, "points", "a vector of [x, y] of finite numbers");
    }
    points.push_back(Apply(transform, p.Items[0].Number, p.Items[1].Number));
  }
  Planar shape;
  if (const Value* paths = args.Get("paths", 1))
  {
    if (paths->Type != Value::Kind::Vector)
    {
      args.Wrong(*paths, "paths", "a vector of paths");
    }
    for (const Value& path : paths->Items)
    {
      if (path.Type != Value::Kind::Vector)
      {
        args.Wrong(path, "paths", "a vector of paths, each a vector of point ids");
      }
      std::vector<Point2>& outline = shape.Outlines.emplace_back();
      for (const Value& id : path.Items)
      {
        if (id.Type != Value::Kind::Number || id.Number != std::floor(id.Number) || id.Number < 0 ||
          id.Number >= double(points.size()))
        {
          args.Wrong(id, "paths", "point ids of 'points'");
        }
        outline.push_back(points[static_cast<size_t>(id.Number)]);
      }
    }
  }
  else
  {
    shape.Outlines.push_back(points);
  }
  // OpenSCAD fills a polygon's paths by the even-odd rule: inner paths are holes.
  return Sanitize(shape, ClipperLib::pftEvenOdd);
}

Planar Combine(PlanarOperation operation, const std::vector<const Planar*>& children)
{
  if (children.empty() || (operation == PlanarOperation::Difference && children[0]->Empty()))
  {
    return {};
  }
  const double scale = ClipperScale(children);
  ClipperLib::Paths result = ToClipper(*children[0], scale);
  for (size_t i = 1; i < children.size(); ++i)
  {
    if (operation == PlanarOperation::Intersection && result.empty())
    {
      break;
    }
    ClipperLib::Clipper clipper;
    clipper.AddPaths(result, ClipperLib::ptSubject, true);
    clipper.AddPaths(ToClipper(*children[i], scale), ClipperLib::ptClip, true);
    const ClipperLib::ClipType type = operation == PlanarOperation::Union ? ClipperLib::ctUnion
      : operation == PlanarOperation::Intersection ? ClipperLib::ctIntersection
                                                   : ClipperLib::ctDifference;
    ClipperLib::Paths out;
    clipper.Execute(type, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    result = std::move(out);
  }
  return FromClipper(result, scale);
}

Planar ConvexHull2(const std::vector<const Planar*>& children)
{
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  std::vector<Point> points, hull;
  for (const Planar* child : children)
  {
    for (const auto& outline : child->Outlines)
    {
      for (const Point2& p : outline)
      {
        points.emplace_back(p[0], p[1]);
      }
    }
  }
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  Planar shape;
  if (hull.size() >= 3)
  {
    std::vector<Point2>& outline = shape.Outlines.emplace_back();
    for (const Point& p : hull)
    {
      outline.push_back({ p.x(), p.y() });
    }
  }
  return shape;
}

Planar MinkowskiSum2(const std::vector<const Planar*>& children, const double placement[2])
{
  if (children.empty())
  {
    return Planar();
  }
  // One scale for all: the sums' coordinates stay well inside Clipper's range.
  const double scale = ClipperScale(children);
  ClipperLib::Paths sum = ToClipper(*children[0], scale);
  for (size_t i = 1; i < children.size(); ++i)
  {
    const double back[12] = { 1, 0, 0, -placement[0], 0, 1, 0, -placement[1], 0, 0, 1, 0 };
    const ClipperLib::Paths next = ToClipper(Transformed(*children[i], back), scale);
    ClipperLib::Paths terms;
    for (const auto& b : next)
    {
      for (const auto& a : sum)
      {
        ClipperLib::Paths convolved;
        ClipperLib::MinkowskiSum(a, b, convolved, true);
        terms.insert(terms.end(), convolved.begin(), convolved.end());
      }
    }
    auto fill = [&](const ClipperLib::Paths& moved, const ClipperLib::Paths& by) {
      for (const auto& outer : by)
      {
        if (outer.empty() || !ClipperLib::Orientation(outer))
        {
          continue; // holes move nothing
        }
        for (const auto& path : moved)
        {
          terms.push_back(path);
          for (auto& p : terms.back())
          {
            p.X += outer[0].X;
            p.Y += outer[0].Y;
          }
        }
      }
    };
    fill(sum, next);
    fill(next, sum);
    ClipperLib::Clipper clipper;
    clipper.AddPaths(terms, ClipperLib::ptSubject, true);
    sum.clear();
    clipper.Execute(ClipperLib::ctUnion, sum, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  }
  return FromClipper(sum, scale);
}

Planar UnionOfPolygons(const std::vector<std::vector<Point2>>& polygons)
{
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  Planar turned;
  for (const auto& polygon : polygons)
  {
    if (polygon.size() < 3)
    {
      continue;
    }
    // A simple polygon turns at its lowest-leftmost point as it runs, strictly.
    const size_t n = polygon.size();
    const size_t m =
      static_cast<size_t>(std::min_element(polygon.begin(), polygon.end()) - polygon.begin());
    const Point2 &a = polygon[(m + n - 1) % n], &b = polygon[m], &c = polygon[(m + 1) % n];
    const CGAL::Orientation turn =
      CGAL::orientation(Point(a[0], a[1]), Point(b[0], b[1]), Point(c[0], c[1]));
    if (turn == CGAL::COLLINEAR)
    {
      continue; // seen edge-on: it bounds nothing
    }
    turned.Outlines.push_back(polygon);
    if (turn == CGAL::CLOCKWISE)
    {
      std::reverse(turned.Outlines.back().begin(), turned.Outlines.back().end());
    }
  }
  return Sanitize(turned, ClipperLib::pftNonZero);
}

Planar Offset(const Planar& shape, const Arguments& args, const OpenSCADFacets& facets)
{
  const Value* r = args.Get("r", 0);
  const double delta = r ? args.Number("r", 0, 0) : args.Number("delta", -1, 1);
  const bool chamfer = args.Flag("chamfer", -1);
  if (shape.Empty() || !std::isfinite(delta))
  {
    return {};
  }
  const double scale = ClipperScale({ &shape }) / 2; // room for the growth
  ClipperLib::ClipperOffset offset;
  if (r)
  {
    // OpenSCAD: arcs of the circle of radius |r| under the facet controls.
    const int n = CircleSegments(std::fabs(delta), OpenSCADTessellation(facets));
    offset.ArcTolerance = std::fabs(delta) * scale * (1 - std::cos(Pi / n));
  }
  offset.MiterLimit = 1e6; // OpenSCAD's: delta keeps sharp corners
  offset.AddPaths(ToClipper(shape, scale),
    r           ? ClipperLib::jtRound
      : chamfer ? ClipperLib::jtSquare
                : ClipperLib::jtMiter,
    ClipperLib::etClosedPolygon);
  ClipperLib::Paths out;
  offset.Execute(out, delta * scale);
  return Sanitize(FromClipper(out, scale), ClipperLib::pftNonZero);
}

Planar Transformed(const Planar& shape, const double transform[12])
{
  Planar moved = shape;
  for (auto& outline : moved.Outlines)
  {
    for (Point2& p : outline)
    {
      p = Apply(transform, p[0], p[1]);
    }
  }
  return Sanitize(moved, ClipperLib::pftNonZero);
}

/** The outlines with every corner of the shape that lies inside an edge (exactly) put into it. */
std::vector<std::vector<Point2>> WithTouchingCorners(const Planar& shape)
{
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  std::vector<Point2> corners;
  for (const auto& outline : shape.Outlines)
  {
    corners.insert(corners.end(), outline.begin(), outline.end());
  }
  std::sort(corners.begin(), corners.end());
  std::vector<std::vector<Point2>> outlines;
  for (const auto& outline : shape.Outlines)
  {
    std::vector<Point2>& split = outlines.emplace_back();
    for (size_t i = 0; i < outline.size(); ++i)
    {
      const Point2 &a = outline[i], &b = outline[(i + 1) % outline.size()];
      split.push_back(a);
      const Point pa(a[0], a[1]), pb(b[0], b[1]);
      std::vector<Point2> inside;
      const Point2 lo = { std::min(a[0], b[0]), -std::numeric_limits<double>::infinity() };
      for (auto c = std::lower_bound(corners.begin(), corners.end(), lo);
           c != corners.end() && (*c)[0] <= std::max(a[0], b[0]); ++c)
      {
        const Point pc((*c)[0], (*c)[1]);
        if (CGAL::orientation(pa, pc, pb) == CGAL::COLLINEAR &&
          CGAL::collinear_are_strictly_ordered_along_line(pa, pc, pb))
        {
          inside.push_back(*c);
        }
      }
      // In order from a; a corner several outlines share once.
      std::sort(inside.begin(), inside.end(), [&](const Point2& p, const Point2& q) {
        return p != q &&
          CGAL::collinear_are_ordered_along_line(pa, Point(p[0], p[1]), Point(q[0], q[1]));
      });
      inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
      split.insert(split.end(), inside.begin(), inside.end());
    }
  }
  return outlines;
}

namespace
{
using ExactPoint = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;

ExactPoint Exact(const Point2& p)
{
  return ExactPoint(p[0], p[1]);
}

/** Whether q lies on the ray from o through p (neither is o). */
bool OnRay(const ExactPoint& o, const ExactPoint& p, const ExactPoint& q)
{
  return CGAL::orientation(o, p, q) == CGAL::COLLINEAR &&
    CGAL::compare(p.x(), o.x()) == CGAL::compare(q.x(), o.x()) &&
    CGAL::compare(p.y(), o.y()) == CGAL::compare(q.y(), o.y());
}

/** The directions from o to p and to q by their counter-clockwise turn from the direction to
 * `from`, exactly (orientations of the points): -1 p first, 0 the same direction, 1 q first. */
int CompareAround(
  const ExactPoint& o, const ExactPoint& from, const ExactPoint& p, const ExactPoint& q)
{
  // 0 up to half a turn (excluded), 1 beyond: opposite directions fall in different halves.
  auto half = [&](const ExactPoint& x) {
    const CGAL::Orientation turn = CGAL::orientation(o, from, x);
    return turn == CGAL::LEFT_TURN || (turn == CGAL::COLLINEAR && OnRay(o, from, x)) ? 0 : 1;
  };
  const int hp = half(p), hq = half(q);
  if (hp != hq)
  {
    return hp < hq ? -1 : 1;
  }
  const CGAL::Orientation turn = CGAL::orientation(o, p, q);
  return turn == CGAL::LEFT_TURN ? -1 : (turn == CGAL::RIGHT_TURN ? 1 : 0);
}
}

Planar Spliced(const Planar& shape)
{
  // Every point a node with its successor; the visits of one position, by their ways in and
  // out sorted around it: each way out pairs with the way in next counter-clockwise from it,
  // the region's angle between them.
  std::vector<Point2> points;
  std::vector<size_t> next;
  std::map<std::pair<double, double>, std::vector<size_t>> visits;
  for (const auto& outline : WithTouchingCorners(shape))
  {
    const size_t first = points.size();
    for (size_t i = 0; i < outline.size(); ++i)
    {
      visits[{ outline[i][0], outline[i][1] }].push_back(points.size());
      points.push_back(outline[i]);
      next.push_back(i + 1 < outline.size() ? points.size() : first);
    }
  }
  std::vector<size_t> previous(next.size());
  for (size_t k = 0; k < next.size(); ++k)
  {
    previous[next[k]] = k;
  }
  std::vector<size_t> spliced = next;
  for (const auto& visit : visits)
  {
    const std::pair<double, double>& position = visit.first;
    const std::vector<size_t>& at = visit.second;
    if (at.size() < 2)
    {
      continue;
    }
    struct Way
    {
      ExactPoint To;
      bool Out;
      size_t Visit;
    };
    std::vector<Way> ways;
    for (size_t v : at)
    {
      ways.push_back({ Exact(points[next[v]]), true, v });
      ways.push_back({ Exact(points[previous[v]]), false, v });
    }
    const ExactPoint o(position.first, position.second), from = ways.front().To;
    std::stable_sort(ways.begin(), ways.end(),
      [&](const Way& a, const Way& b) { return CompareAround(o, from, a.To, b.To) < 0; });
    for (size_t w = 0; w < ways.size(); ++w)
    {
      const Way& in = ways[(w + 1) % ways.size()];
      if (ways[w].Out && !in.Out)
      {
        spliced[in.Visit] = next[ways[w].Visit];
      }
    }
  }
  Planar result;
  std::vector<uint8_t> done(points.size(), 0);
  for (size_t start = 0; start < points.size(); ++start)
  {
    std::vector<Point2> outline;
    for (size_t k = start; !done[k]; k = spliced[k])
    {
      done[k] = 1;
      outline.push_back(points[k]);
    }
    if (!outline.empty())
    {
      result.Outlines.push_back(std::move(outline));
    }
  }
  return result;
}

bool Triangulate(const Planar& shape, std::vector<int32_t>& triangles)
{
  std::vector<Vec3> points;
  std::vector<int32_t> offsets{ 0 }, ids; // one id a position: the first copy's
  std::map<std::pair<double, double>, std::vector<int32_t>> copies; // the points at a position
  for (const auto& outline : shape.Outlines)
  {
    for (const Point2& p : outline)
    {
      std::vector<int32_t>& same = copies[{ p[0], p[1] }];
      const int32_t id = static_cast<int32_t>(points.size());
      same.push_back(id);
      ids.push_back(same.front());
      points.emplace_back(p[0], p[1], 0);
    }
    offsets.push_back(static_cast<int32_t>(ids.size()));
  }
  // Triangulated with one point a position (exact predicates on the coordinates as they are).
  triangles.clear();
  if (!TriangulateWinding(offsets, ids, points.data(), Vec3(0, 0, 1), false, false, triangles))
  {
    return false;
  }
  // Outlines that touch at a point (as Clipper leaves them) each have a copy of it, and the
  // walls of an extrusion are built on each. A corner there is the copy whose outline has the
  // triangle in its angle (the region is left of every outline, holes included): counter-
  // clockwise from its way out to its way in, where the triangle's next corner lies.
  std::vector<int32_t> previous(points.size()), next(points.size());
  for (size_t l = 0; l + 1 < offsets.size(); ++l)
  {
    for (int32_t k = offsets[l]; k < offsets[l + 1]; ++k)
    {
      previous[k] = k > offsets[l] ? k - 1 : offsets[l + 1] - 1;
      next[k] = k + 1 < offsets[l + 1] ? k + 1 : offsets[l];
    }
  }
  auto exact = [&](int32_t id) { return ExactPoint(points[id].x, points[id].y); };
  for (size_t t = 0; t < triangles.size(); t += 3)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int32_t corner = triangles[t + c];
      const auto& same = copies[{ points[corner].x, points[corner].y }];
      if (same.size() < 2)
      {
        continue;
      }
      const ExactPoint o = exact(corner), toward = exact(triangles[t + (c + 1) % 3]);
      for (int32_t copy : same)
      {
        const ExactPoint out = exact(next[copy]), in = exact(previous[copy]);
        // A way in along the way out: the outline's angle is the whole turn.
        if (CompareAround(o, out, in, out) == 0 || CompareAround(o, out, toward, in) < 0)
        {
          triangles[t + c] = copy;
          break;
        }
      }
    }
  }
  return true;
}
}
}
