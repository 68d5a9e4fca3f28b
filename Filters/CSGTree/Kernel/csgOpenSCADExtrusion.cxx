// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADExtrusion.h"

#include "csgPrimitiveTessellation.h"
#include "csgScene.h"
#include "csgTreeToMesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace csg
{
namespace openscad
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double Radians(double degrees)
{
  return degrees * Pi / 180;
}

int Fragments(double radius, const OpenSCADFacets& facets)
{
  return CircleSegments(radius, OpenSCADTessellation(facets));
}

double SignedArea(const std::vector<Point2>& outline)
{
  double area = 0;
  for (size_t i = 0; i < outline.size(); ++i)
  {
    const Point2& a = outline[i];
    const Point2& b = outline[(i + 1) % outline.size()];
    area += a[0] * b[1] - a[1] * b[0];
  }
  return area / 2;
}

/** Builds the mesh from point ids, dropping triangles that a weld made degenerate. */
struct Builder
{
  Mesh M;
  void Triangle(int64_t a, int64_t b, int64_t c)
  {
    if (a != b && b != c && c != a)
    {
      M.AddFacet({ a, b, c });
    }
  }
  std::shared_ptr<const MeshLeaf> Finish(
    const double placement[12], const char* module, int line, int column)
  {
    for (size_t i = 0; i < M.Points.size(); i += 3)
    {
      const Vec3 w = TransformPoint(placement, Vec3(&M.Points[i]));
      M.Points[i] = w.x;
      M.Points[i + 1] = w.y;
      M.Points[i + 2] = w.z;
    }
    std::string problem;
    auto leaf = MeshLeaf::Make(std::move(M), &problem);
    if (!leaf)
    {
      Fail(line, column, std::string(module) + ": " + problem);
    }
    return leaf;
  }
};

// Layers of a linear_extrude: beyond this, memory runs out before anyone needs them.
constexpr int MaxSlices = 1 << 16;

/** The length of the Archimedean spiral r = a theta from 0 to theta. */
double ArchimedesLength(double a, double theta)
{
  return 0.5 * a * (theta * std::sqrt(1 + theta * theta) + std::asinh(theta));
}

/**
 * OpenSCAD's slices of a linear_extrude that does not give them (its Calc::get_helix_slices,
 * get_conical_helix_slices and get_diagonal_slices): segments along the path of the farthest
 * point as long as $fa/$fs/$fn make a circle's, at least three per turn; a twist with a
 * non-uniform scale counts as the helix (as openscad 2021 does, measured on its volumes).
 */
double DefaultSlices(
  const Planar& shape, double height, double twist, const Point2& scale, const OpenSCADFacets& f)
{
  const double fa = std::max(f.Fa, 0.01), fs = std::max(f.Fs, 0.01); // OpenSCAD's least
  double reach = 0, shift = 0; // largest |v|^2, and largest |v - scale v|^2
  for (const auto& outline : shape.Outlines)
  {
    for (const Point2& v : outline)
    {
      reach = std::max(reach, v[0] * v[0] + v[1] * v[1]);
      const double dx = v[0] * (1 - scale[0]), dy = v[1] * (1 - scale[1]);
      shift = std::max(shift, dx * dx + dy * dy);
    }
  }
  const bool uniform = scale[0] == scale[1];
  if (twist == 0)
  {
    if (uniform || std::sqrt(shift) < OpenSCADGridFine || !std::isfinite(f.Fn))
    {
      return 1;
    }
    return std::max(
      f.Fn > 0 ? std::floor(f.Fn) : std::ceil(std::sqrt(shift + height * height) / fs), 1.0);
  }
  const double turn = std::fabs(twist);
  const double least = std::max(std::ceil(turn / 120), 1.0);
  const double r = std::sqrt(reach);
  if (r < OpenSCADGridFine || !std::isfinite(f.Fn))
  {
    return least;
  }
  if (f.Fn > 0)
  {
    return std::max(std::ceil(turn / 360 * f.Fn), least);
  }
  const double t = Radians(turn);
  double length;
  if (uniform && scale[0] != 1)
  {
    // A conical helix: the part of the spiral r = a theta that the scaling sweeps.
    const double end = scale[0] > 1 ? t * scale[0] / (scale[0] - 1) : t / (1 - scale[0]);
    const double a = r / end;
    const double spiral = ArchimedesLength(a, end) - ArchimedesLength(a, end - t);
    length = std::sqrt(spiral * spiral + height * height);
  }
  else
  {
    const double c = height / t; // a helix of pitch 2 pi c
    length = t * std::sqrt(reach + c * c);
  }
  return std::max(std::min(std::ceil(turn / fa), std::ceil(length / fs)), least);
}

// OpenSCAD takes two wall diagonals as equally long within this ratio (its sgn_vdiff, 10 ppm of
// their mean), and then splits by the turn's direction: part of the volume it computes.
constexpr double EqualDiagonals = 1e-5;

/** -1, 0 or 1 as |a - b| is shorter than, as long as or longer than |c - d| (OpenSCAD's test). */
int CompareLengths(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const double l1 = std::hypot(a[0] - b[0], a[1] - b[1]), l2 = std::hypot(c[0] - d[0], c[1] - d[1]);
  if (2 * std::fabs(l1 - l2) <= EqualDiagonals * (l1 + l2))
  {
    return 0;
  }
  return l1 < l2 ? -1 : 1;
}

/** The scale argument as [sx, sy]. */
Point2 Scale(const Arguments& args)
{
  const Value* s = args.Get("scale");
  if (!s)
  {
    return { 1, 1 };
  }
  if (s->Type == Value::Kind::Number)
  {
    return { s->Number, s->Number };
  }
  if (s->Type != Value::Kind::Vector || s->Items.size() != 2 ||
    s->Items[0].Type != Value::Kind::Number || s->Items[1].Type != Value::Kind::Number)
  {
    args.Wrong(*s, "scale", "a number or [x, y]");
  }
  return { s->Items[0].Number, s->Items[1].Number };
}
}

std::shared_ptr<const MeshLeaf> LinearExtrude(const Planar& outlines, const Arguments& args,
  const OpenSCADFacets& facets, const double placement[12], int line, int column)
{
  const Planar shape = Spliced(outlines); // closed around points where outlines touch
  if (const Value* v = args.Get("v"))
  {
    Fail(v->Line, v->Column, "linear_extrude: 'v' (an oblique direction) is not supported");
  }
  const double height = args.Number("height", 0, 100);
  const double twist = args.Number("twist", -1, 0);
  const Point2 scale = Scale(args);
  if (shape.Empty() || !(height > 0 && height < std::numeric_limits<double>::infinity()))
  {
    return nullptr;
  }
  if (!(scale[0] > 0 && scale[1] > 0 && std::isfinite(scale[0]) && std::isfinite(scale[1])) ||
    !std::isfinite(twist))
  {
    Fail(line, column, "linear_extrude: scale must be positive and twist finite");
  }
  const double layers = args.Get("slices") ? std::max(1.0, std::floor(args.Number("slices", -1, 1)))
                                           : DefaultSlices(shape, height, twist, scale, facets);
  if (!(layers <= MaxSlices))
  {
    std::ostringstream message;
    message << "linear_extrude: " << layers << " slices (at most " << MaxSlices << ")";
    Fail(line, column, message.str());
  }
  const int slices = static_cast<int>(layers);
  const double z0 = args.Flag("center", -1) ? -height / 2 : 0;

  std::vector<int32_t> cap;
  if (!Triangulate(shape, cap))
  {
    Fail(line, column, "linear_extrude: the shape does not tessellate");
  }
  Builder b;
  int64_t count = 0;
  for (const auto& outline : shape.Outlines)
  {
    count += static_cast<int64_t>(outline.size());
  }
  for (int k = 0; k <= slices; ++k)
  {
    const double t = double(k) / slices, angle = -Radians(twist * t);
    const double sx = 1 + (scale[0] - 1) * t, sy = 1 + (scale[1] - 1) * t;
    const double c = std::cos(angle), s = std::sin(angle);
    for (const auto& outline : shape.Outlines)
    {
      for (const Point2& p : outline)
      {
        b.M.AddPoint(sx * (c * p[0] - s * p[1]), sy * (s * p[0] + c * p[1]), z0 + height * t);
      }
    }
  }
  for (size_t i = 0; i < cap.size(); i += 3)
  {
    b.Triangle(cap[i + 2], cap[i + 1], cap[i]); // the bottom faces down
    b.Triangle(slices * count + cap[i], slices * count + cap[i + 1], slices * count + cap[i + 2]);
  }
  // OpenSCAD's add_slice: each wall quad split along its shorter diagonal; where both are as
  // long, by the direction of the turn, the other way round for holes.
  const bool backTwist = twist <= 0;
  const auto xy = [&b](int64_t id) { return Point2{ b.M.Points[3 * id], b.M.Points[3 * id + 1] }; };
  int64_t first = 0;
  for (const auto& outline : shape.Outlines)
  {
    const int64_t n = static_cast<int64_t>(outline.size());
    const bool flip = (SignedArea(outline) < 0) != backTwist;
    for (int k = 0; k < slices; ++k)
    {
      for (int64_t i = 0; i < n; ++i)
      {
        const int64_t prev1 = k * count + first + i, curr1 = k * count + first + (i + 1) % n;
        const int64_t prev2 = prev1 + count, curr2 = curr1 + count;
        const int shorter = CompareLengths(xy(prev1), xy(curr2), xy(curr1), xy(prev2));
        if (shorter < 0 || (shorter == 0 && !flip))
        {
          b.Triangle(curr1, curr2, prev1);
          b.Triangle(prev2, prev1, curr2);
        }
        else
        {
          b.Triangle(curr1, prev2, prev1);
          b.Triangle(curr1, curr2, prev2);
        }
      }
    }
    first += n;
  }
  return b.Finish(placement, "linear_extrude", line, column);
}

std::shared_ptr<const MeshLeaf> RotateExtrude(const Planar& outlines, const Arguments& args,
  const OpenSCADFacets& facets, const double placement[12], int line, int column)
{
  const Planar shape = Spliced(outlines); // closed around points where outlines touch
  const double angle = std::clamp(args.Number("angle", -1, 360), -360.0, 360.0);
  if (shape.Empty() || angle == 0 || !std::isfinite(angle))
  {
    return nullptr;
  }
  const bool full = std::fabs(angle) == 360;
  // Legacy OpenSCAD starts a full turn on the -x axis, a partial one on +x.
  const double start = args.Number("start", -1, full ? 180 : 0);
  double lo = 0, hi = 0;
  for (const auto& outline : shape.Outlines)
  {
    for (const Point2& p : outline)
    {
      lo = std::min(lo, p[0]);
      hi = std::max(hi, p[0]);
    }
  }
  if (lo < 0 && hi > 0)
  {
    Fail(line, column,
      "rotate_extrude: all points must have the same x sign (range is " + std::to_string(lo) +
        " to " + std::to_string(hi) + ")");
  }
  const double side = hi > 0 ? 1 : -1; // a profile on the -x side turns as its mirror image
  const int steps =
    std::max(1, static_cast<int>(Fragments(std::max(hi, -lo), facets) * std::fabs(angle) / 360));
  const int rings = full ? steps : steps + 1;

  Builder b;
  // ids[ring][point]: points on the axis are one point for every ring.
  std::vector<std::vector<int64_t>> ids(rings);
  std::vector<Point2> profile;
  for (const auto& outline : shape.Outlines)
  {
    for (const Point2& p : outline)
    {
      profile.push_back({ side * p[0], p[1] });
    }
  }
  for (int j = 0; j < rings; ++j)
  {
    const double theta = Radians(start + angle * j / steps);
    for (size_t i = 0; i < profile.size(); ++i)
    {
      const Point2& p = profile[i];
      ids[j].push_back(j > 0 && p[0] == 0
          ? ids[0][i]
          : b.M.AddPoint(p[0] * std::cos(theta), p[0] * std::sin(theta), p[1]));
    }
  }
  size_t first = 0;
  for (const auto& outline : shape.Outlines)
  {
    const size_t n = outline.size();
    for (int j = 0; j < steps; ++j)
    {
      const auto& r0 = ids[j];
      const auto& r1 = ids[(j + 1) % rings];
      for (size_t i = 0; i < n; ++i)
      {
        const size_t u = first + i, v = first + (i + 1) % n;
        // Counter-clockwise from outside for a counter-clockwise profile turned by +angle;
        // MeshLeaf turns the whole outward otherwise (a mirrored profile, a negative angle).
        b.Triangle(r0[u], r1[u], r1[v]);
        b.Triangle(r0[u], r1[v], r0[v]);
      }
    }
    first += n;
  }
  if (!full)
  {
    std::vector<int32_t> cap;
    if (!Triangulate(shape, cap))
    {
      Fail(line, column, "rotate_extrude: the shape does not tessellate");
    }
    // The start cap faces back along the turn, the end cap forward.
    for (size_t i = 0; i < cap.size(); i += 3)
    {
      b.Triangle(ids[0][cap[i]], ids[0][cap[i + 1]], ids[0][cap[i + 2]]);
      b.Triangle(ids[steps][cap[i + 2]], ids[steps][cap[i + 1]], ids[steps][cap[i]]);
    }
  }
  return b.Finish(placement, "rotate_extrude", line, column);
}
}
}
