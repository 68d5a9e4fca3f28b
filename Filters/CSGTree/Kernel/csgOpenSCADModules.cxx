// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADModules.h"

#include <string>
#include <utility>

namespace csg
{
namespace openscad
{
Module Classify(const Token& name)
{
  static const std::pair<const char*, Module> known[] = { { "union", Module::Union },
    { "group", Module::Union }, { "render", Module::Union },
    { "intersection", Module::Intersection }, { "difference", Module::Difference },
    { "multmatrix", Module::Multmatrix }, { "color", Module::Color }, { "sphere", Module::Sphere },
    { "cube", Module::Cube }, { "cylinder", Module::Cylinder },
    { "polyhedron", Module::Polyhedron }, { "import", Module::Import }, { "hull", Module::Hull },
    { "minkowski", Module::Minkowski }, { "square", Module::Square }, { "circle", Module::Circle },
    { "polygon", Module::Polygon }, { "text", Module::Text },
    { "linear_extrude", Module::LinearExtrude }, { "rotate_extrude", Module::RotateExtrude },
    { "offset", Module::Offset }, { "resize", Module::Resize },
    { "projection", Module::Projection } };
  for (const auto& [text, module] : known)
  {
    if (name.Text == text)
    {
      return module;
    }
  }
  // Names that only .scad source uses: the export writes transforms as multmatrix.
  static const char* const source[] = { "module", "function", "for", "if", "else", "let", "include",
    "use", "each", "echo", "assert", "intersection_for", "translate", "rotate", "scale", "mirror",
    "children" };
  std::string hint =
    " (supported: union, difference, intersection, group, render, multmatrix, "
    "color, hull, minkowski, sphere, cube, cylinder, polyhedron, import, square, circle, polygon, "
    "text, offset, linear_extrude, rotate_extrude, resize, projection)";
  for (const char* s : source)
  {
    if (name.Text == s)
    {
      hint = " (OpenSCAD source: export the CSG tree with `openscad -o model.csg model.scad`)";
    }
  }
  Fail(name.Line, name.Column, "unsupported construct '" + name.Text + "'" + hint);
}
}
}
