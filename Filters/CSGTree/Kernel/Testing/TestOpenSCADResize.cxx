// SPDX-License-Identifier: BSD-3-Clause
// OpenSCAD's resize(newsize, auto) of solids and 2D shapes: the child's bounding box scaled
// about the origin to the given sizes, then placed; meshed volumes and boxes against the
// analytic ones.
#include "csgOpenSCADCheck.h"
#include "csgTestCheck.h"

#include <cmath>

int main()
{
  csgtest::CheckOpenSCADVolume("box", "resize([2, 3, 4]) cube(1);", 24, 0, 4);
  csgtest::CheckOpenSCADVolume(
    "auto on every axis", "resize(newsize = [4, 0, 0], auto = true) cube([1, 2, 3]);", 384);
  // y by 3, x by the same ratio (auto), z kept.
  csgtest::CheckOpenSCADVolume("auto on one axis",
    "resize(newsize = [0, 6, 0], auto = [1, 0, 0]) cube([1, 2, 3]);", 3 * 6 * 3);
  csgtest::CheckOpenSCADVolume("a negative size is ignored", "resize([-5, 0, 0]) cube(1);", 1);
  // The child spans z 1..2: scaled by 4 about the origin to 4..8, then moved up 5.
  csgtest::CheckOpenSCADVolume("about the origin, then placed",
    "multmatrix([[1, 0, 0, 10], [0, 1, 0, 0], [0, 0, 1, 5], [0, 0, 0, 1]]) resize([0, 0, 4]) "
    "multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 1]]) cube(1);",
    4, 9, 13);
  // The box of a difference is that of its exact mesh: the notch leaves it 2 x 2 x 2.
  csgtest::CheckOpenSCADVolume(
    "notched cube", "resize([4, 4, 4]) difference() { cube(2); cube(1); }", (8 - 1) * 8, 0, 4);
  // The $fn = 4 sphere is a square prism (its corners on the axes) sqrt(2) wide, deep and high
  // of volume sqrt(2); resized to 2 x 4 x 6 its volume grows by 48 / sqrt(2)^3.
  csgtest::CheckOpenSCADVolume(
    "sphere of OpenSCAD's tessellation", "resize([2, 4, 6]) sphere(r = 1, $fn = 4);", 24);
  csgtest::CheckOpenSCADVolume(
    "2D, auto", "linear_extrude(height = 1) resize([4, 0], auto = true) square([1, 2]);", 4 * 8);
  // The $fn = 4 circle is the square of corners (+-1, 0), (0, +-1): 2 x 2, area 2.
  csgtest::CheckOpenSCADVolume(
    "2D circle", "linear_extrude(height = 2) resize([3, 5]) circle(r = 1, $fn = 4);", 15);
  csgtest::CheckOpenSCADRefused("malformed size", "resize(newsize = \"big\") cube(1);",
    "line 1, column 18: resize: 'newsize' must be a number or a vector of numbers");
  return csgtest::Finish("TestOpenSCADResize");
}
