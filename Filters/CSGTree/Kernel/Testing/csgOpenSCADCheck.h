// SPDX-License-Identifier: BSD-3-Clause
// OpenSCAD text through the importer and CSG -> mesh: checks shared by the tests of its
// node kinds.
#ifndef csgOpenSCADCheck_h
#define csgOpenSCADCheck_h

#include "csgSceneOpenSCAD.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"
#include "csgTreeToMesh.h"

#include <cmath>
#include <string>
#include <vector>

namespace csgtest
{
/** The model meshes closed with `expected` volume (1e-9 relative) and, where zLo and zHi are
 * given, its root box spans exactly that range of z. */
inline void CheckOpenSCADVolume(const char* name, const std::string& openscad, double expected,
  double zLo = NAN, double zHi = NAN)
{
  csg::Scene scene;
  std::vector<csg::OpenSCADFacets> facets;
  std::string error;
  if (!csg::ReadSceneOpenSCAD(openscad, scene, &error, &facets))
  {
    CSG_CHECK(false, "%s: %s", name, error.c_str());
    return;
  }
  csg::TreeToMeshOptions options;
  options.PrimitiveTessellation = csg::OpenSCADTessellations(facets);
  const csg::TreeToMeshResult r = csg::TreeToMesh(scene, options);
  const TopologyReport t =
    CheckTopology(r.Surface.Points, r.Surface.FacetOffsets, r.Surface.FacetVertices);
  CSG_CHECK(r.Ok && r.Errors == 0 && t.IsClosedManifold(), "%s: %s", name, r.ErrorMessage.c_str());
  const double volume = csg::MeshVolume(r.Surface);
  CSG_CHECK(std::abs(volume - expected) <= 1e-9 * expected, "%s: volume %.12g, expected %.12g",
    name, volume, expected);
  if (!std::isnan(zLo))
  {
    const csg::Box& box = scene.Bounds[scene.Root];
    CSG_CHECK(box.lo.z == zLo && box.hi.z == zHi, "%s: z from %g to %g, expected %g to %g", name,
      box.lo.z, box.hi.z, zLo, zHi);
  }
}

/** The importer refuses the model with an error containing `says`. */
inline void CheckOpenSCADRefused(const char* name, const std::string& openscad, const char* says)
{
  csg::Scene scene;
  std::string error;
  const bool read = csg::ReadSceneOpenSCAD(openscad, scene, &error);
  CSG_CHECK(!read && error.find(says) != std::string::npos, "%s: '%s' lacks '%s'", name,
    error.c_str(), says);
}
}

#endif
