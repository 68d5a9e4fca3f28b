// SPDX-License-Identifier: BSD-3-Clause
// OpenSCAD's projection(cut) of solids onto the plane z = 0: the union of the facets'
// shadows, or the section by the plane (through the exact intersection with the half space
// below it); extruded, the volumes against the analytic ones (which OpenSCAD 2021 gives too).
#include "csgOpenSCADCheck.h"
#include "csgTestCheck.h"

#include <cmath>

int main()
{
  csgtest::CheckOpenSCADVolume(
    "shadow of a box", "linear_extrude(height = 1) projection() cube([2, 3, 4]);", 6);
  // A unit cube turned 45 degrees about x: its shadow is 1 by sqrt(2), half its facets seen
  // from below (clockwise), the two end facets edge-on.
  csgtest::CheckOpenSCADVolume("shadow of a turned cube",
    "linear_extrude(height = 1) projection() multmatrix([[1, 0, 0, 0], [0, 0.7071067811865476, "
    "-0.7071067811865476, 0], [0, 0.7071067811865476, 0.7071067811865476, 0], [0, 0, 0, 1]]) "
    "cube(1);",
    std::sqrt(2.0));
  csgtest::CheckOpenSCADVolume("shadow of a notched box (its exact mesh)",
    "linear_extrude(height = 1) projection() difference() { cube(2); cube([1, 1, 2]); }", 3);
  csgtest::CheckOpenSCADVolume("2D children of a projection count as empty",
    "linear_extrude(height = 1) projection() { square(5); cube(1); }", 1);
  // A pyramid on a 2 x 2 base at z = -1 with its apex at z = 1: cut at mid-height, a unit
  // square.
  csgtest::CheckOpenSCADVolume("section of a pyramid",
    "linear_extrude(height = 2) projection(cut = true) polyhedron(points = [[-1, -1, -1], [1, "
    "-1, -1], [1, 1, -1], [-1, 1, -1], [0, 0, 1]], faces = [[0, 1, 2, 3], [4, 1, 0], [4, 2, 1], "
    "[4, 3, 2], [4, 0, 3]]);",
    2);
  csgtest::CheckOpenSCADVolume("section of a box with a hole",
    "linear_extrude(height = 1) projection(cut = true) difference() { multmatrix([[1, 0, 0, 0], "
    "[0, 1, 0, 0], [0, 0, 1, -1], [0, 0, 0, 1]]) cube([4, 4, 2]); multmatrix([[1, 0, 0, 1], [0, "
    "1, 0, 1], [0, 0, 1, -2], [0, 0, 0, 1]]) cube([2, 2, 4]); }",
    12);
  // The plane through a facet: the solid's own facet, from above or from below.
  csgtest::CheckOpenSCADVolume("section at a bottom facet",
    "linear_extrude(height = 1) projection(cut = true) cube([2, 3, 1]);", 6);
  csgtest::CheckOpenSCADVolume("section at a top facet",
    "linear_extrude(height = 1) projection(cut = true) multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], "
    "[0, 0, 1, -1], [0, 0, 0, 1]]) cube([2, 3, 1]);",
    6);
  // Placed after projecting: the shadow moves with the enclosing transform's 2D part.
  csgtest::CheckOpenSCADVolume("placed",
    "linear_extrude(height = 1) multmatrix([[2, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, "
    "1]]) projection() cube([1, 3, 1]);",
    6);
  csgtest::CheckOpenSCADRefused("a section missing the solid",
    "linear_extrude(height = 1) projection(cut = true) multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], "
    "[0, 0, 1, 1], [0, 0, 0, 1]]) cube(1);",
    "the model is empty");
  csgtest::CheckOpenSCADRefused("malformed cut",
    "linear_extrude(height = 1) projection(cut = \"yes\") cube(1);",
    "projection: 'cut' must be true or false");
  return csgtest::Finish("TestOpenSCADProjection");
}
