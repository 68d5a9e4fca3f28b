// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenSCADSolids_h
#define csgOpenSCADSolids_h

#include "csgOpenSCADSyntax.h"
#include "csgScene.h"
#include "csgSceneOpenSCAD.h"

#include <string>

namespace csg
{
namespace openscad
{
/** $fn, $fa, $fs of an instantiation, OpenSCAD's defaults where absent. */
OpenSCADFacets FacetControls(const Arguments& args);

/**
 * sphere(r | d), cube(size, center) or cylinder(h, r | r1, r2 | d | d1, d2, center), `module`
 * by name, as a primitive under the composed `transform` (3x4, finite): a pure translation
 * baked into its parameters, any other map kept as its transform. False when it is empty
 * (no volume, as OpenSCAD renders it: a size or radius <= 0, a singular transform).
 */
bool Solid(const std::string& module, const Arguments& args, const double transform[12],
  Primitive& primitive);
}
}

#endif
