// SPDX-License-Identifier: BSD-3-Clause
#include "csgSilhouetteCone.h"

#include "csgTessellation.h"

#include <algorithm>
#include <map>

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

double Orient(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/**
 * GLU may join three collinear corners of different loop edges into a zero-area triangle,
 * which has no plane for the boolean. Its long edge is interior (the loops do not touch), so
 * flipping that edge with the neighbouring triangle leaves two proper triangles. Exact: the
 * pixel coordinates are multiples of half a pixel. False if flips do not converge.
 */
bool FlipZeroAreaTriangles(const std::vector<Vec3>& pixels, std::vector<int32_t>& triangles)
{
  const size_t count = triangles.size() / 3;
  for (size_t flips = 0; flips <= count; ++flips)
  {
    size_t t = 0;
    while (t < count &&
      Orient(
        pixels[triangles[3 * t]], pixels[triangles[3 * t + 1]], pixels[triangles[3 * t + 2]]) != 0)
    {
      ++t;
    }
    if (t == count)
    {
      return true;
    }
    // Rotate to (p, m, r) with m between p and r: the long edge is r -> p.
    int32_t* tri = &triangles[3 * t];
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 &p = pixels[tri[0]], &m = pixels[tri[1]], &r = pixels[tri[2]];
      if (Dot(p - m, r - m) < 0)
      {
        break;
      }
      std::rotate(tri, tri + 1, tri + 3);
    }
    const int32_t p = tri[0], m = tri[1], r = tri[2];
    std::map<std::pair<int32_t, int32_t>, size_t> edgeTriangle;
    for (size_t u = 0; u < count; ++u)
    {
      for (int k = 0; k < 3; ++k)
      {
        edgeTriangle[{ triangles[3 * u + k], triangles[3 * u + (k + 1) % 3] }] = u;
      }
    }
    const auto neighbour = edgeTriangle.find({ p, r });
    if (neighbour == edgeTriangle.end())
    {
      return false;
    }
    int32_t* other = &triangles[3 * neighbour->second];
    const int32_t d = other[0] != p && other[0] != r ? other[0]
      : other[1] != p && other[1] != r               ? other[1]
                                                     : other[2];
    tri[0] = p, tri[1] = m, tri[2] = d;
    other[0] = m, other[1] = r, other[2] = d;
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
  Tessellator tessellator;
  if (!tessellator.Tessellate(loopOffsets, loopPoints, pixels.data(), Vec3(0, 0, 1), triangles) ||
    !FlipZeroAreaTriangles(pixels, triangles))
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
