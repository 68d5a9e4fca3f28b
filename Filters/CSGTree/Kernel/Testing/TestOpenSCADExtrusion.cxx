// SPDX-License-Identifier: BSD-3-Clause
// OpenSCAD's 2D shapes (square, circle, polygon, 2D booleans, offset, 2D transforms) through
// linear_extrude and rotate_extrude: closed meshes with their analytic volumes, and the
// errors OpenSCAD users meet (a 2D model, a profile across the axis); 2D mixed with 3D as
// OpenSCAD takes it.
#include "csgOpenSCADCheck.h"
#include "csgTestCheck.h"

#include <cmath>
#include <string>

namespace
{
constexpr double Pi = 3.14159265358979323846;

std::string Translate(double x, double y, double z, const std::string& child)
{
  return "multmatrix([[1, 0, 0, " + std::to_string(x) + "], [0, 1, 0, " + std::to_string(y) +
    "], [0, 0, 1, " + std::to_string(z) + "], [0, 0, 0, 1]]) " + child;
}
}

int main()
{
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
  return csgtest::Finish("TestOpenSCADExtrusion");
}
