// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenSCADModules_h
#define csgOpenSCADModules_h

#include "csgOpenSCADSyntax.h"

#include <cstdint>

namespace csg
{
namespace openscad
{
/** The modules of OpenSCAD's CSG export that the importer reads. */
enum class Module : uint8_t
{
  Union,
  Intersection,
  Difference,
  Multmatrix,
  Color,
  Sphere,
  Cube,
  Cylinder,
  Polyhedron,
  Import,
  Hull,
  Minkowski,
  Square,
  Circle,
  Polygon,
  Text,
  LinearExtrude,
  RotateExtrude,
  Offset,
  Resize,
  Projection
};

/** The module a name instantiates; fails naming the construct when it is not supported (with
 * a hint when it is OpenSCAD source rather than its export). */
Module Classify(const Token& name);
}
}

#endif
