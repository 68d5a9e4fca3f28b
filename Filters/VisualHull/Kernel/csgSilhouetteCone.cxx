// SPDX-License-Identifier: BSD-3-Clause
#include "csgSilhouetteCone.h"

#include "csgExactTriangulation.h"

#include <algorithm>
#include <cmath>

namespace csg
{
namespace
{
bool Fail(const std::string& message, std::string* error)
{
  if (error)
  {
    *error = message;
  }
  return false;
}
}

bool MakeSilhouetteCone(const Camera& camera, const Silhouette& silhouette, double nearDepth,
  double farDepth, Mesh& cone, std::string* error)
{
  std::string problem;
  if (!ValidateCamera(camera, &problem))
  {
    return Fail("camera: " + problem, error);
  }
  if (!(0 < nearDepth && nearDepth < farDepth && std::isfinite(farDepth)))
  {
    return Fail("the depths must satisfy 0 < near < far", error);
  }

  // Loop k of the caps; corner i of all loops together is cone points 2i (near), 2i+1 (far).
  std::vector<int32_t> loopOffsets{ 0 }, loopPoints;
  std::vector<Vec3> pixels;
  for (const SilhouetteRegion& region : silhouette.Regions)
  {
    for (size_t l = 0; l <= region.Holes.size(); ++l)
    {
      for (const auto& p : l == 0 ? region.Outer : region.Holes[l - 1])
      {
        loopPoints.push_back(static_cast<int32_t>(pixels.size()));
        pixels.emplace_back(p[0], p[1], 0.0);
      }
      loopOffsets.push_back(static_cast<int32_t>(loopPoints.size()));
    }
  }
  if (pixels.empty())
  {
    return Fail("the silhouette is empty", error);
  }

  // Outer loops are counter-clockwise around +z in the (u, v, 0) plane, holes clockwise:
  // the positive winding rule of the tessellator is the silhouette's inside.
  std::vector<int32_t> triangles;
  // A constrained Delaunay triangulation with exact predicates (pixel coordinates are
  // multiples of half a pixel): no triangle without area, which would give no plane.
  if (!TriangulateWinding(
        loopOffsets, loopPoints, pixels.data(), Vec3(0, 0, 1), false, false, triangles))
  {
    return Fail("the silhouette polygons cannot be triangulated (crossing loops)", error);
  }

  cone = Mesh();
  cone.Points.reserve(6 * pixels.size());
  for (const Vec3& p : pixels)
  {
    const Vec3 n = camera.BackProject(p.x, p.y, nearDepth),
               f = camera.BackProject(p.x, p.y, farDepth);
    cone.AddPoint(n.x, n.y, n.z);
    cone.AddPoint(f.x, f.y, f.z);
  }
  // With positive focal lengths (u, v) -> camera (x, y) keeps orientation, so the far cap,
  // facing +z, keeps the pixel order and the near cap, facing -z, reverses it.
  for (size_t k = 0; k < triangles.size(); k += 3)
  {
    const int64_t a = triangles[k], b = triangles[k + 1], c = triangles[k + 2];
    cone.AddFacet({ 2 * a + 1, 2 * b + 1, 2 * c + 1 });
    cone.AddFacet({ 2 * c, 2 * b, 2 * a });
  }
  // Side quad of edge i -> j: the far cap runs far_i -> far_j, so the side runs far_j -> far_i.
  for (size_t l = 0; l + 1 < loopOffsets.size(); ++l)
  {
    for (int32_t k = loopOffsets[l]; k < loopOffsets[l + 1]; ++k)
    {
      const int64_t i = k, j = k + 1 < loopOffsets[l + 1] ? k + 1 : loopOffsets[l];
      cone.AddFacet({ 2 * i, 2 * j, 2 * j + 1, 2 * i + 1 });
    }
  }
  // A negative focal length mirrors the image: then every facet is inside out.
  if (MeshVolume(cone) < 0)
  {
    for (int64_t f = 0; f < cone.GetNumberOfFacets(); ++f)
    {
      std::reverse(cone.FacetVertices.begin() + cone.FacetOffsets[f],
        cone.FacetVertices.begin() + cone.FacetOffsets[f + 1]);
    }
  }
  return true;
}

bool BoxDepthRange(const Camera& camera, const double boxMin[3], const double boxMax[3],
  double& nearDepth, double& farDepth, std::string* error)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int corner = 0; corner < 8; ++corner)
  {
    const Vec3 p((corner & 1) ? boxMax[0] : boxMin[0], (corner & 2) ? boxMax[1] : boxMin[1],
      (corner & 4) ? boxMax[2] : boxMin[2]);
    const double depth = camera.ToCamera(p).z;
    lo = std::min(lo, depth);
    hi = std::max(hi, depth);
  }
  if (!(hi > 0))
  {
    return Fail("the bounding box lies behind the camera", error);
  }
  nearDepth = std::max(lo, 1e-3 * hi);
  farDepth = hi;
  return true;
}
}
