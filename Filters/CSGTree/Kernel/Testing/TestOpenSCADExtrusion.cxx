// SPDX-License-Identifier: BSD-3-Clause
// OpenSCAD's 2D shapes (square, circle, polygon, 2D booleans, offset, 2D transforms) through
// linear_extrude and rotate_extrude: closed meshes with their analytic volumes, and the
// errors OpenSCAD users meet (a 2D model, a profile across the axis); 2D mixed with 3D as
// OpenSCAD takes it.
#include "csgOpenSCADCheck.h"
#include "csgTestCheck.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

using Point = std::array<double, 2>;

double Area(const std::vector<Point>& p)
{
  double twice = 0;
  for (size_t i = 0; i < p.size(); ++i)
  {
    const Point &a = p[i], &b = p[(i + 1) % p.size()];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return twice / 2;
}

/** The convex polygon `subject` clipped by the convex, counter-clockwise `clip`
 * (Sutherland-Hodgman). */
std::vector<Point> Clip(std::vector<Point> subject, const std::vector<Point>& clip)
{
  for (size_t e = 0; e < clip.size(); ++e)
  {
    const Point &a = clip[e], &b = clip[(e + 1) % clip.size()];
    auto side = [&](const Point& p) {
      return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    };
    std::vector<Point> kept;
    for (size_t i = 0; i < subject.size(); ++i)
    {
      const Point &p = subject[i], &q = subject[(i + 1) % subject.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0)
      {
        kept.push_back(p);
      }
      if ((sp >= 0) != (sq >= 0))
      {
        const double t = sp / (sp - sq);
        kept.push_back({ p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]) });
      }
    }
    subject = std::move(kept);
  }
  return subject;
}

std::string PolygonText(const std::vector<Point>& points)
{
  std::string text = "polygon(points = [";
  char number[64];
  for (size_t i = 0; i < points.size(); ++i)
  {
    std::snprintf(
      number, sizeof(number), "%s[%.17g, %.17g]", i ? ", " : "", points[i][0], points[i][1]);
    text += number;
  }
  return text + "]);";
}

/**
 * Two prisms of one height whose top facets are coplanar: a wall of the second crosses the
 * first, so where its top edge runs inside the first it lies in the first's top facet, and
 * the symbolic perturbation opens a sliver there that has no area once exact. Every output
 * facet must be a triangle (no loop with a fin left for a consumer to mis-triangulate) and
 * the volume twice the footprints' union.
 */
void CheckCoplanarTops()
{
  const double c = std::cos(Pi / 4), r = 0.5;
  const std::vector<Point> rounded = { { 2.5, -2 }, { 2.5, 2 }, { 2 + r * c, 2 + r * c },
    { 2, 2.5 }, { -2, 2.5 }, { -2 - r * c, 2 + r * c }, { -2.5, 2 }, { -2.5, -2 },
    { -2 - r * c, -2 - r * c }, { -2, -2.5 }, { 2, -2.5 }, { 2 + r * c, -2 - r * c } };
  const std::vector<Point> segment = { { 3, 0 }, { 4, 0 }, { 4 * c, 4 * c }, { 3 * c, 3 * c } };
  const double expected = 2 * (Area(rounded) + Area(segment) - Area(Clip(segment, rounded)));
  csgtest::CheckOpenSCADVolume("prisms with coplanar tops",
    "linear_extrude(height = 2) " + PolygonText(rounded) + " linear_extrude(height = 2) " +
      PolygonText(segment),
    expected);
}

std::string Translate(double x, double y, double z, const std::string& child)
{
  return "multmatrix([[1, 0, 0, " + std::to_string(x) + "], [0, 1, 0, " + std::to_string(y) +
    "], [0, 0, 1, " + std::to_string(z) + "], [0, 0, 0, 1]]) " + child;
}

/**
 * Outlines that touch at a point, as Clipper leaves them (a hole touching its outline inside an
 * edge, two squares sharing a corner): the extruded solid pinches along a line there, which it
 * keeps as two points at one position, one on each side. It must be closed and oriented, its
 * every edge between two facets, with the volume of the region.
 */
void CheckTouchingOutlines()
{
  const struct
  {
    const char* Name;
    std::string Text;
    double Volume;
  } cases[] = {
    { "hole touching its outline",
      "linear_extrude(height = 2) difference() { square(4); polygon(points = [[0, 2], [1, 1.5], "
      "[1, 2.5]]); }",
      2 * (16 - 0.5) },
    { "squares sharing a corner",
      "linear_extrude(height = 3) union() { square(1); " + Translate(1, 1, 0, "square(1);") + " }",
      3 * 2 },
  };
  for (const auto& c : cases)
  {
    csg::Scene scene;
    std::vector<csg::OpenSCADFacets> facets;
    std::string error;
    const bool read = csg::ReadSceneOpenSCAD(c.Text, scene, &error, &facets);
    CSG_CHECK(read, "%s: %s", c.Name, error.c_str());
    if (!read)
    {
      continue;
    }
    csg::TreeToMeshOptions options;
    options.PrimitiveTessellation = csg::OpenSCADTessellations(facets);
    const csg::TreeToMeshResult r = csg::TreeToMesh(scene, options);
    const csgtest::TopologyReport t =
      csgtest::CheckTopology(r.Surface.Points, r.Surface.FacetOffsets, r.Surface.FacetVertices);
    CSG_CHECK(r.Ok && t.UnmatchedEdges == 0 && t.RepeatedEdges == 0 && t.DegenerateFacets == 0,
      "%s: %s, %lld unmatched and %lld repeated edges", c.Name, r.ErrorMessage.c_str(),
      (long long)t.UnmatchedEdges, (long long)t.RepeatedEdges);
    const double volume = csg::MeshVolume(r.Surface);
    CSG_CHECK(std::abs(volume - c.Volume) <= 1e-9 * c.Volume, "%s: volume %.12g, expected %.12g",
      c.Name, volume, c.Volume);
  }
}
}

int main()
{
  CheckCoplanarTops();
  csgtest::CheckOpenSCADVolume(
    "square", "linear_extrude(height = 2) square(size = [3, 1.5]);", 9, 0, 2);
  csgtest::CheckOpenSCADVolume("centred frame",
    "linear_extrude(height = 2, center = true) difference() { square(4, center = true); "
    "square(2, center = true); }",
    24, -1, 1);
  csgtest::CheckOpenSCADVolume("frustum by scale",
    "linear_extrude(height = 3, scale = 0.5) square(2, center = true);", 1.0 * (4 + 1 + 2));
  // A regular hexagon of circumradius 1 has area 3 sqrt(3) / 2.
  csgtest::CheckOpenSCADVolume(
    "hexagon", "linear_extrude(height = 1) circle(r = 1, $fn = 6);", 1.5 * std::sqrt(3.0));
  csgtest::CheckOpenSCADVolume("polygon with a hole by its paths",
    "linear_extrude(height = 1) polygon(points = [[0, 0], [4, 0], [4, 4], [0, 4], [1, 1], [1, 3], "
    "[3, 3], [3, 1]], paths = [[0, 1, 2, 3], [4, 5, 6, 7]]);",
    12);
  csgtest::CheckOpenSCADVolume("2D union and intersection",
    "linear_extrude(height = 1) union() { square(2); " + Translate(1, 1, 0, "square(2);") +
      " intersection() { " + Translate(5, 0, 0, "square(2);") + Translate(6, 0, 0, "square(2);") +
      " } }",
    7 + 2);
  CheckTouchingOutlines();
  csgtest::CheckOpenSCADVolume(
    "offset by delta", "linear_extrude(height = 1) offset(delta = 1) square(2);", 16);
  // Chamfers as Clipper's square joins, OpenSCAD's: each corner cut at distance 1 from the
  // old corner, a right triangle of height sqrt(2) - 1 off the mitred corner.
  csgtest::CheckOpenSCADVolume("chamfered offset",
    "linear_extrude(height = 1) offset(delta = 1, chamfer = true) square(2);",
    16 - 4 * (std::sqrt(2.0) - 1) * (std::sqrt(2.0) - 1));
  csgtest::CheckOpenSCADVolume(
    "negative offset", "linear_extrude(height = 1) offset(r = -0.5) square(3);", 4);
  // The extrusion's own transform places the solid; inner 2D transforms move the shape.
  csgtest::CheckOpenSCADVolume("placed extrusion",
    Translate(0, 0, 5, "linear_extrude(height = 2) " + Translate(1, 0, 0, "square(1);")), 2, 5, 7);
  // OpenSCAD: the first child sets an operation's dimension, the other one's are empty.
  csgtest::CheckOpenSCADVolume("a 3D union with a square", "union() { cube(2); square(5); }", 8);
  csgtest::CheckOpenSCADRefused("a 3D intersection with a square",
    "intersection() { cube(2); square(5); }", "the model is empty");
  csgtest::CheckOpenSCADVolume("extrusion under a 3D difference",
    "difference() { cube(4); linear_extrude(height = 10) " + Translate(1, 1, 0, "square(2);") +
      " }",
    64 - 16);

  // rotate_extrude with n steps: a cross-section at height z is an n-gon annulus, of area
  // n/2 sin(2 pi / n) (r2^2 - r1^2).
  const std::string profile = Translate(2, 0, 0, "square(1);");
  csgtest::CheckOpenSCADVolume(
    "ring", "rotate_extrude($fn = 8) " + profile, 4 * std::sin(Pi / 4) * 5, 0, 1);
  csgtest::CheckOpenSCADVolume(
    "quarter ring", "rotate_extrude(angle = 90, $fn = 8) " + profile, 1 * std::sin(Pi / 4) * 5);
  csgtest::CheckOpenSCADVolume("profile on the axis", "rotate_extrude($fn = 12) square([1, 2]);",
    6 * std::sin(Pi / 6) * 1 * 2);
  csgtest::CheckOpenSCADVolume("profile on the -x side",
    "rotate_extrude($fn = 8) " + Translate(-3, 0, 0, "square(1);"), 4 * std::sin(Pi / 4) * 5);

  csgtest::CheckOpenSCADRefused("a 2D model", "square(1);", "the model is 2D");
  csgtest::CheckOpenSCADRefused(
    "a 2D union with a solid", "union() { square(1); cube(1); }", "the model is 2D");
  csgtest::CheckOpenSCADRefused("across the axis",
    "rotate_extrude() " + Translate(-0.5, 0, 0, "square(1);"),
    "rotate_extrude: all points must have the same x sign");
  csgtest::CheckOpenSCADRefused("oblique extrusion",
    "linear_extrude(height = 1, v = [0, 1, 1]) square(1);",
    "'v' (an oblique direction) is not supported");
  // Requests that would exhaust memory are one error, not an attempt.
  csgtest::CheckOpenSCADRefused("a twist of a billion degrees",
    "linear_extrude(height = 1, twist = 1e9) square(1);", "slices (at most 65536)");
  csgtest::CheckOpenSCADRefused("a circle of a billion segments",
    "linear_extrude(height = 1) circle(r = 1, $fn = 1e9);", "'$fn' must be at most 4096");
  // 2D minkowski(), as OpenSCAD's applyMinkowski: of convex shapes the areas add their mixed
  // area (twice the edges' lengths times the other's support), e.g. 2 x 1 and the $fn = 4
  // diamond of radius 1: 2 + 2 (2 + 1) + 2; a hole shrinks by the other shape.
  csgtest::CheckOpenSCADVolume("2D minkowski of squares",
    "linear_extrude(height = 1) minkowski() { square(2); square(1); }", 9);
  csgtest::CheckOpenSCADVolume("2D minkowski with a diamond",
    "linear_extrude(height = 1) minkowski() { square([2, 1]); circle(r = 1, $fn = 4); }", 10);
  csgtest::CheckOpenSCADVolume("2D minkowski of a frame",
    "linear_extrude(height = 1) minkowski() { difference() { square(10); " +
      Translate(3, 3, 0, "square(4);") + " } circle(r = 1, $fn = 4); }",
    100 + 40 + 2 - 2 * 2);
  csgtest::CheckOpenSCADVolume("2D minkowski of three",
    "linear_extrude(height = 2) minkowski() { square(1); square(1); square(1); }", 18);
  // Placed, as the 3D one: [0, 3]^2 turned a quarter and moved by (2, 2) once, in square(3).
  csgtest::CheckOpenSCADVolume("2D minkowski placed",
    "linear_extrude(height = 1) intersection() { square(3); multmatrix([[0, -1, 0, 2], "
    "[1, 0, 0, 2], [0, 0, 1, 0], [0, 0, 0, 1]]) minkowski() { square(1); square(1); square(1); } }",
    2);
  return csgtest::Finish("TestOpenSCADExtrusion");
}
