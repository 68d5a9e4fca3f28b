// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgOpenSCADText_h
#define csgOpenSCADText_h

#include "csgOpenSCADPlanar.h"
#include "csgOpenSCADSyntax.h"
#include "csgSceneOpenSCAD.h"

namespace csg
{
namespace openscad
{
/**
 * text(text, size, font, halign, valign, spacing, direction, language, script) under the 2D part
 * of `transform` (3x4), laid out as OpenSCAD 2021's FreetypeRenderer does, with the libraries
 * it uses: the font fontconfig matches to the name (OpenSCAD's "Liberation Sans:style=Regular"
 * when none is given; directories in OPENSCAD_FONT_PATH are searched too), glyphs shaped by
 * HarfBuzz, outlines from FreeType at OpenSCAD's scale, each curve cut into
 * max(floor(fragments(size) / 8) + 1, 2) pieces, the glyphs united by the nonzero rule.
 * Fails naming the module (at line and column) when fontconfig finds no font or FreeType cannot
 * read it.
 */
Planar Text(const Arguments& args, const OpenSCADFacets& facets, const double transform[12],
  int line, int column);
}
}

#endif
