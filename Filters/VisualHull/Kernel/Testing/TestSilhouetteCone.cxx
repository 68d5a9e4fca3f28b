// SPDX-License-Identifier: BSD-3-Clause
// Viewing cones: closed outward 2-manifolds (a tunnel per silhouette hole), the exact volume
// of a polygon-based frustum of a pyramid, and containment of the object points that project
// inside the silhouette.
#include "csgPaperCases.h"
#include "csgSilhouetteCone.h"
#include "csgSyntheticViews.h"
#include "csgTestCheck.h"
#include "csgTestSolid.h"
#include "csgTestTopology.h"

#include <opencv2/imgproc.hpp>

namespace
{
csgtest::TopologyReport Topology(const csg::Mesh& m)
{
  return csgtest::CheckTopology(m.Points, m.FacetOffsets, m.FacetVertices);
}

double SilhouetteArea(const csg::Silhouette& s)
{
  double area = 0;
  for (const auto& r : s.Regions)
  {
    area += csg::SignedArea(r.Outer);
    for (const auto& h : r.Holes)
    {
      area += csg::SignedArea(h);
    }
  }
  return area;
}

/** {C + d ray(u, v)}: the Jacobian is d^2 / (fx fy), so V = A (far^3 - near^3) / (3 fx fy). */
double FrustumVolume(
  const csg::Camera& c, const csg::Silhouette& s, double nearDepth, double farDepth)
{
  return SilhouetteArea(s) * (std::pow(farDepth, 3) - std::pow(nearDepth, 3)) /
    (3 * std::abs(c.K[0] * c.K[4]));
}

void CheckCone(const char* what, const csg::Camera& camera, const csg::Silhouette& s,
  double nearDepth, double farDepth, int64_t euler, const csg::Mesh* object)
{
  csg::Mesh cone;
  std::string error;
  CSG_CHECK(csg::MakeSilhouetteCone(camera, s, nearDepth, farDepth, cone, &error), "%s: %s", what,
    error.c_str());
  const auto t = Topology(cone);
  CSG_CHECK(t.IsClosedManifold(), "%s: not a closed manifold (unmatched %lld, repeated %lld)", what,
    (long long)t.UnmatchedEdges, (long long)t.RepeatedEdges);
  CSG_CHECK(t.EulerCharacteristic() == euler, "%s: Euler %lld, expected %lld", what,
    (long long)t.EulerCharacteristic(), (long long)euler);
  const double volume = csg::MeshVolume(cone),
               expected = FrustumVolume(camera, s, nearDepth, farDepth);
  CSG_CHECK(std::abs(volume - expected) <= 1e-9 * expected, "%s: volume %.12g, expected %.12g",
    what, volume, expected);
  if (!object)
  {
    return;
  }
  int inside = 0, wrong = 0;
  for (int64_t i = 0; i < object->GetNumberOfPoints(); ++i)
  {
    const csg::Vec3 p(&object->Points[3 * i]);
    double u = 0, v = 0;
    if (camera.Project(p, u, v) && csg::SilhouetteContains(s, u, v))
    {
      ++inside;
      wrong += std::abs(csgtest::WindingNumber(cone, p) - 1) > 1e-6;
    }
  }
  CSG_CHECK(inside > object->GetNumberOfPoints() / 2 && wrong == 0,
    "%s: %d of %d object points projecting inside are outside the cone", what, wrong, inside);
}

void TestSphereCones()
{
  const double center[3] = { 0.2, -0.1, 0.3 };
  const csg::Mesh sphere = csg::MakeUVSphere(center, 1.0, 32, 16);
  const auto cameras = csg::MakeSphereCameras(6, csg::Vec3(center), 3.0, 226, 200, 200);
  csg::SilhouetteOptions options;
  options.Tolerance = 0.5;
  for (size_t i = 0; i < cameras.size(); ++i)
  {
    cv::Mat mask;
    csg::Silhouette s;
    std::string error;
    CSG_CHECK(csg::RasterizeMask(sphere, cameras[i], mask, &error) &&
        csg::ExtractSilhouette(mask, options, s, &error),
      "view %zu: %s", i, error.c_str());
    double nearDepth = 0, farDepth = 0;
    const double lo[3] = { -1, -1.2, -0.8 }, hi[3] = { 1.3, 1.1, 1.4 };
    CSG_CHECK(
      csg::BoxDepthRange(cameras[i], lo, hi, nearDepth, farDepth, &error), "%s", error.c_str());
    CSG_CHECK(nearDepth > 0.5 && farDepth < 5.5 && nearDepth < farDepth, "depths %g %g", nearDepth,
      farDepth);
    const std::string what = "sphere view " + std::to_string(i);
    CheckCone(what.c_str(), cameras[i], s, nearDepth, farDepth, 2, &sphere);
  }
}

void TestRingCone()
{
  // The ring's hole becomes a tunnel: genus 1; the axis through the hole is outside.
  cv::Mat ring = cv::Mat::zeros(200, 200, CV_8UC1);
  cv::circle(ring, { 100, 100 }, 60, 255, cv::FILLED);
  cv::circle(ring, { 100, 100 }, 25, 0, cv::FILLED);
  cv::circle(ring, { 100, 100 }, 8, 255, cv::FILLED); // and an island in the hole
  csg::Silhouette s;
  std::string error;
  CSG_CHECK(csg::ExtractSilhouette(ring, csg::SilhouetteOptions(), s, &error), "%s", error.c_str());
  const csg::Camera camera =
    csg::MakeLookAtCamera({ 0, 0, 5 }, { 0, 0, 0 }, { 0, 1, 0 }, 150, 200, 200);
  // Torus (Euler 0) plus the island's cone (Euler 2).
  CheckCone("ring", camera, s, 2, 8, 2, nullptr);
  csg::Mesh cone;
  csg::MakeSilhouetteCone(camera, s, 2, 8, cone, &error);
  const csg::Vec3 inHole = camera.BackProject(100, 70 + 0.5 * 25 - 0.5 * 8, 5);
  CSG_CHECK(std::abs(csgtest::WindingNumber(cone, inHole)) < 1e-6, "the tunnel is filled");
  CSG_CHECK(std::abs(csgtest::WindingNumber(cone, camera.BackProject(100, 100, 5)) - 1) < 1e-6,
    "the island's cone is missing");
  CSG_CHECK(csgtest::Components(cone) == 2, "%d components", csgtest::Components(cone));

  // A mirrored image (negative focal length) still gives an outward cone.
  csg::Camera mirrored = camera;
  mirrored.K[0] = -mirrored.K[0];
  CheckCone("mirrored ring", mirrored, s, 2, 8, 2, nullptr);

  CSG_CHECK(!csg::MakeSilhouetteCone(camera, s, 3, 2, cone, &error) &&
      error == "the depths must satisfy 0 < near < far",
    "bad depths: %s", error.c_str());
  CSG_CHECK(!csg::MakeSilhouetteCone(camera, csg::Silhouette(), 1, 2, cone, &error) &&
      error == "the silhouette is empty",
    "empty: %s", error.c_str());
  double nearDepth = 0, farDepth = 0;
  const double lo[3] = { -1, -1, 6 }, hi[3] = { 1, 1, 7 };
  CSG_CHECK(
    !csg::BoxDepthRange(camera, lo, hi, nearDepth, farDepth, &error), "box behind accepted");
}
}

int main()
{
  TestSphereCones();
  TestRingCone();
  return csgtest::Finish("TestSilhouetteCone");
}
