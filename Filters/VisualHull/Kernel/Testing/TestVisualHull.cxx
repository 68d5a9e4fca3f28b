// SPDX-License-Identifier: BSD-3-Clause
// Visual hulls of synthetic views (QuickCSG §9.1): for a convex object the hull contains the
// object and shrinks onto it as nested camera sets grow (volume ratio non-increasing in N,
// towards 1); a torus seen through its hole gives a closed hull of genus 1.
#include "csgPaperCases.h"
#include "csgSyntheticViews.h"
#include "csgTestCheck.h"
#include "csgTestSolid.h"
#include "csgTestTopology.h"
#include "csgVisualHull.h"

#include <chrono>
#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Focal = 226; // the unit object fills about 160 of the 200 pixels at distance 3
constexpr int Size = 200;
constexpr double Distance = 3;

csg::SilhouetteOptions Options(double tolerance = 1.0)
{
  csg::SilhouetteOptions options;
  options.Tolerance = tolerance;
  return options;
}

std::vector<csg::Silhouette> Silhouettes(
  const csg::Mesh& object, const std::vector<csg::Camera>& cameras, double tolerance = 1.0)
{
  std::vector<csg::Silhouette> silhouettes(cameras.size());
  for (size_t i = 0; i < cameras.size(); ++i)
  {
    cv::Mat mask;
    std::string error;
    CSG_CHECK(csg::RasterizeMask(object, cameras[i], mask, &error) &&
        csg::ExtractSilhouette(mask, Options(tolerance), silhouettes[i], &error),
      "view %zu: %s", i, error.c_str());
  }
  return silhouettes;
}

csg::VisualHullResult Hull(const std::vector<csg::Camera>& cameras,
  const std::vector<csg::Silhouette>& silhouettes, size_t count)
{
  csg::VisualHullOptions options;
  options.NearDepth = 0.5 * Distance;
  options.FarDepth = 2 * Distance;
  options.Boolean.NumberOfThreads = 2;
  const auto result =
    csg::ComputeVisualHull(std::vector<csg::Camera>(cameras.begin(), cameras.begin() + count),
      std::vector<csg::Silhouette>(silhouettes.begin(), silhouettes.begin() + count), options);
  CSG_CHECK(result.Ok, "%zu views: %s", count, result.ErrorMessage.c_str());
  return result;
}

/** Object points outside the hull by more than `tolerance`. */
int PointsOutside(const csg::Mesh& object, const csg::Mesh& hull, double tolerance)
{
  int outside = 0;
  for (int64_t i = 0; i < object.GetNumberOfPoints(); ++i)
  {
    const csg::Vec3 p(&object.Points[3 * i]);
    outside +=
      csgtest::WindingNumber(hull, p) < 0.5 && csgtest::SurfaceDistance(hull, p) > tolerance;
  }
  return outside;
}

void TestConvergence(const char* name, const csg::Mesh& object)
{
  const std::vector<int> counts{ 4, 8, 16, 32 };
  const auto cameras =
    csg::MakeSphereCameras(counts.back(), { 0, 0, 0 }, Distance, Focal, Size, Size);
  const auto silhouettes = Silhouettes(object, cameras);
  const double volume = csg::MeshVolume(object);
  // Silhouette outlines are within about half a pixel of the true one (pixel-centre sampling)
  // and approxPolyDP moves them up to Tolerance more: allow 1 + Tolerance pixels at the far
  // side of the object.
  const double pixel = (Distance + 1) / Focal;
  const double containment = (1 + Options().Tolerance) * pixel;
  double previous = std::numeric_limits<double>::infinity();
  for (int count : counts)
  {
    const auto start = std::chrono::steady_clock::now();
    const csg::VisualHullResult result = Hull(cameras, silhouettes, count);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto t = csgtest::CheckTopology(
      result.Hull.Points, result.Hull.FacetOffsets, result.Hull.FacetVertices);
    const double ratio = csg::MeshVolume(result.Hull) / volume;
    const int outside = PointsOutside(object, result.Hull, containment);
    std::printf("%s N=%2d: volume ratio %.5f, %lld cone facets -> %lld hull triangles, "
                "%.3f s (cones %.3f s, boolean %.3f s), %d of %lld vertices outside by > %.4f\n",
      name, count, ratio, (long long)result.Statistics.ConeFacets,
      (long long)result.Hull.GetNumberOfFacets(), seconds, result.Statistics.ConeSeconds,
      result.Statistics.BooleanSeconds, outside, (long long)object.GetNumberOfPoints(),
      containment);
    CSG_CHECK(t.IsClosedManifold(),
      "%s N=%d: hull not a closed manifold (unmatched %lld, "
      "pinched %lld, duplicates %lld)",
      name, count, (long long)t.UnmatchedEdges, (long long)t.PinchedVertices,
      (long long)t.DuplicatePoints);
    CSG_CHECK(t.EulerCharacteristic() == 2, "%s N=%d: Euler %lld", name, count,
      (long long)t.EulerCharacteristic());
    CSG_CHECK(result.Statistics.Boolean.Errors == 0, "%s N=%d: %lld boolean errors", name, count,
      (long long)result.Statistics.Boolean.Errors);
    CSG_CHECK(outside == 0, "%s N=%d: %d object vertices outside the hull", name, count, outside);
    // Nested camera sets: the hull can only shrink (to rounding).
    CSG_CHECK(ratio <= previous * (1 + 1e-9), "%s N=%d: ratio %.6f grew from %.6f", name, count,
      ratio, previous);
    CSG_CHECK(
      ratio >= 0.99, "%s N=%d: ratio %.5f, the hull lost part of the object", name, count, ratio);
    previous = ratio;
  }
  CSG_CHECK(previous <= 1.02, "%s: ratio %.5f at N=32, not converging", name, previous);
}

/** The exact kernel meets the symmetric views' cones exactly: edges of one cone through edges
 * of another (views 45 degrees apart) give each facet along them the same sliver, which must
 * cancel. */
void TestTorusGenus()
{
  // Views along the axis and 30 degrees off it, above and below, all seeing through the hole
  // (fewer views leave ghost components in the hull, as visual hulls do).
  const double center[3] = { 0, 0, 0 }, axis[3] = { 0, 0, 1 };
  const csg::Mesh torus = csg::MakeTorus(center, axis, 0.7, 0.25, 48, 16);
  std::vector<csg::Camera> cameras{ csg::MakeLookAtCamera({ 0, 0, Distance }, { 0, 0, 0 },
                                      { 0, 1, 0 }, Focal, Size, Size),
    csg::MakeLookAtCamera({ 0, 0, -Distance }, { 0, 0, 0 }, { 0, 1, 0 }, Focal, Size, Size) };
  for (int i = 0; i < 8; ++i)
  {
    const double phi = 2 * Pi * i / 8, tilt = Pi / 6, z = (i % 2 ? -1 : 1) * std::cos(tilt);
    const csg::Vec3 eye =
      Distance * csg::Vec3(std::sin(tilt) * std::cos(phi), std::sin(tilt) * std::sin(phi), z);
    cameras.push_back(csg::MakeLookAtCamera(eye, { 0, 0, 0 }, { 0, 0, 1 }, Focal, Size, Size));
  }
  const auto silhouettes = Silhouettes(torus, cameras);
  for (const auto& s : silhouettes)
  {
    CSG_CHECK(s.Regions.size() == 1 && s.Regions[0].Holes.size() == 1, "the hole is not seen");
  }
  const csg::VisualHullResult result = Hull(cameras, silhouettes, cameras.size());
  const auto t =
    csgtest::CheckTopology(result.Hull.Points, result.Hull.FacetOffsets, result.Hull.FacetVertices);
  const double ratio = csg::MeshVolume(result.Hull) / csg::MeshVolume(torus);
  std::printf("torus N=%zu: volume ratio %.4f, %lld triangles, Euler %lld, %d component(s), "
              "boolean %.3f s (topology %.3f, kd vertices %.3f, facets %.3f), %lld cone facets\n",
    cameras.size(), ratio, (long long)result.Hull.GetNumberOfFacets(),
    (long long)t.EulerCharacteristic(), csgtest::Components(result.Hull),
    result.Statistics.BooleanSeconds, result.Statistics.Boolean.TopologySeconds,
    result.Statistics.Boolean.KdVerticesSeconds, result.Statistics.Boolean.FacetsSeconds,
    (long long)result.Statistics.ConeFacets);
  CSG_CHECK(t.IsClosedManifold(), "torus hull not a closed manifold");
  CSG_CHECK(t.EulerCharacteristic() == 0 && csgtest::Components(result.Hull) == 1,
    "torus hull: Euler %lld, %d components (genus 1 expected)", (long long)t.EulerCharacteristic(),
    csgtest::Components(result.Hull));
  CSG_CHECK(csgtest::WindingNumber(result.Hull, { 0, 0, 0 }) < 0.5, "the hole is filled");
  CSG_CHECK(ratio > 0.97, "torus ratio %.4f", ratio);
}
}

int main()
{
  const double center[3] = { 0, 0, 0 };
  TestConvergence("sphere", csg::MakeUVSphere(center, 1.0, 48, 24));
  // An ellipsoid: the sphere scaled, still convex, no view sees it symmetric.
  csg::Mesh ellipsoid = csg::MakeUVSphere(center, 1.0, 48, 24);
  for (size_t i = 0; i < ellipsoid.Points.size(); ++i)
  {
    ellipsoid.Points[i] *= (i % 3 == 0 ? 1.0 : i % 3 == 1 ? 0.75 : 0.5);
  }
  TestConvergence("ellipsoid", ellipsoid);
  TestTorusGenus();
  return csgtest::Finish("TestVisualHull");
}
