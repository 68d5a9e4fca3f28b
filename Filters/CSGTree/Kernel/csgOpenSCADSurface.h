// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenSCADSurface_h
#define csgOpenSCADSurface_h

#include "csgMeshLeaf.h"
#include "csgOpenSCADSyntax.h"

#include <memory>
#include <string>

namespace csg
{
namespace openscad
{
/**
 * surface(file, center, invert) as OpenSCAD 2021 builds it, a mesh leaf under `transform`
 * (3x4). The heights come from a .dat grid (one row of numbers a line, row r at y = r; blank
 * and '#' lines skipped, a missing value 0, reading stopping at the first word that is not a
 * number) or from a PNG (read by libpng; 100 / 255 of its luminance 0.2126 R + 0.7152 G +
 * 0.0722 B, or of 1 minus it with invert, as OpenSCAD computes it; its top row at the largest
 * y). Each cell is cut into four triangles about its centre at the mean of its corners; walls
 * go down to min(0, lowest - 1), closed by a flat bottom; center puts the grid's middle at the
 * origin. The file is relative to `directory`. Fails naming the module and the file when it
 * cannot be read or holds fewer than 2 x 2 values.
 */
std::shared_ptr<const MeshLeaf> HeightMap(const Arguments& args, const std::string& directory,
  const double transform[12], int line, int column);
}
}

#endif
