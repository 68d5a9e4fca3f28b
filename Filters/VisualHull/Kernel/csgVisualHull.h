// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgVisualHull_h
#define csgVisualHull_h

#include "csgCamera.h"
#include "csgMesh.h"
#include "csgNaryBoolean.h"
#include "csgSilhouette.h"

#include <string>
#include <vector>

namespace csg
{
struct VisualHullOptions
{
  // Depth range of every cone, used when UseBoundingBox is false.
  double NearDepth = 0, FarDepth = 0;
  // Otherwise each cone spans the box's depth range (BoxDepthRange) and the box itself is one
  // more input of the intersection: the hull is then clipped to it.
  bool UseBoundingBox = false;
  double BoxMin[3] = { 0, 0, 0 }, BoxMax[3] = { 0, 0, 0 };
  NaryBooleanOptions Boolean;
};

struct VisualHullStatistics
{
  int Cones = 0;
  int64_t ConeFacets = 0;    // all cones together
  double ConeSeconds = 0;    // building the cones
  double BooleanSeconds = 0; // their n-ary intersection
  NaryBooleanStatistics Boolean;
};

struct VisualHullResult
{
  bool Ok = false;
  std::string ErrorMessage;       // set when Ok is false, naming the view
  Mesh Hull;                      // triangles unless options.Boolean.OutputTriangles is false
  std::vector<int32_t> ConeIndex; // per hull facet: the view whose cone it lies on (the box: last)
  VisualHullStatistics Statistics;
};

/**
 * The visual hull of calibrated silhouettes (QuickCSG §9.1): one viewing cone per view
 * (MakeSilhouetteCone), all of them intersected in one csg::ComputeNaryBoolean pass with the
 * "intersection" function. cameras[i] sees silhouettes[i].
 */
VisualHullResult ComputeVisualHull(const std::vector<Camera>& cameras,
  const std::vector<Silhouette>& silhouettes, const VisualHullOptions& options);

/** The intersection of closed solids, e.g. cones made by the caller. */
VisualHullResult IntersectCones(const std::vector<Mesh>& cones, const NaryBooleanOptions& options);
}

#endif
