// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgPaperCases_h
#define csgPaperCases_h

#include "csgMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
/** Closed, outward-oriented primitive meshes (counter-clockwise seen from outside). */
Mesh MakeBox(const double min[3], const double max[3]);
Mesh MakeUVSphere(const double center[3], double radius, int slices, int stacks);
/** Torus around `axis` (any direction) through `center`; quads, `major` x `minor` segments. */
Mesh MakeTorus(const double center[3], const double axis[3], double majorRadius, double minorRadius,
  int majorSegments, int minorSegments);

/** A benchmark case of the QuickCSG paper (§8): inputs and the expression over them. */
struct PaperCase
{
  std::string Name;
  std::string Description;
  std::vector<Mesh> Inputs;
  std::string Expression;
};

/** Names: t1, t2, sphere-sphere, cubes30, t1-100k, t1-1m. Empty Inputs for an unknown name. */
PaperCase MakePaperCase(const std::string& name, uint64_t seed = 1);
std::vector<std::string> PaperCaseNames();
}

#endif
