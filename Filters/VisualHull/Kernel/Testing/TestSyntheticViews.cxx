// SPDX-License-Identifier: BSD-3-Clause
// The synthetic dataset generator: the rasterizer sets exactly the pixels whose centre ray
// hits the mesh, camera prefixes are nested, and masks + cameras.json written to disk read
// back into the same visual hull.
#include "csgPaperCases.h"
#include "csgSyntheticViews.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"
#include "csgVisualHull.h"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <unistd.h>

namespace
{
/** Brute force: does the ray through the pixel centre cross a triangle of the fan? */
bool RayHits(const csg::Mesh& mesh, const csg::Camera& camera, double u, double v)
{
  const csg::Vec3 o = camera.Center(), d = camera.PixelDirection(u, v);
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const int64_t* ids = mesh.FacetVertices.data() + mesh.FacetOffsets[f];
    const int64_t n = mesh.FacetOffsets[f + 1] - mesh.FacetOffsets[f];
    for (int64_t k = 1; k + 1 < n; ++k)
    {
      const csg::Vec3 a(&mesh.Points[3 * ids[0]]), b(&mesh.Points[3 * ids[k]]),
        c(&mesh.Points[3 * ids[k + 1]]);
      // Signs of the ray against the three edges (Plücker-style triple products).
      const double s0 = csg::Dot(d, csg::Cross(a - o, b - o));
      const double s1 = csg::Dot(d, csg::Cross(b - o, c - o));
      const double s2 = csg::Dot(d, csg::Cross(c - o, a - o));
      if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0))
      {
        return true;
      }
    }
  }
  return false;
}

void TestRasterizer()
{
  const double center[3] = { 0.1, 0, -0.1 };
  const csg::Mesh sphere = csg::MakeUVSphere(center, 1.0, 24, 12);
  const auto cameras = csg::MakeSphereCameras(3, { 0, 0, 0 }, 3.0, 110, 100, 100);
  for (size_t i = 0; i < cameras.size(); ++i)
  {
    cv::Mat mask;
    std::string error;
    CSG_CHECK(csg::RasterizeMask(sphere, cameras[i], mask, &error), "%s", error.c_str());
    int mismatches = 0;
    for (int v = 0; v < mask.rows; ++v)
    {
      for (int u = 0; u < mask.cols; ++u)
      {
        mismatches += (mask.at<uint8_t>(v, u) != 0) != RayHits(sphere, cameras[i], u, v);
      }
    }
    CSG_CHECK(mismatches == 0 && cv::countNonZero(mask) > 1000,
      "view %zu: %d pixels differ from "
      "ray casting (%d set)",
      i, mismatches, cv::countNonZero(mask));
  }
  csg::Camera inside = cameras[0];
  cv::Mat mask;
  std::string error;
  inside.T = { 0, 0, 0 }; // the camera at the origin, inside the sphere
  CSG_CHECK(!csg::RasterizeMask(sphere, inside, mask, &error) &&
      error.find("not in front of the camera") != std::string::npos,
    "camera inside the mesh: %s", error.c_str());
}

void TestNestedCameras()
{
  const auto few = csg::MakeSphereCameras(8, { 1, 2, 3 }, 4.0, 200, 64, 48);
  const auto many = csg::MakeSphereCameras(16, { 1, 2, 3 }, 4.0, 200, 64, 48);
  bool same = true;
  for (size_t i = 0; i < few.size(); ++i)
  {
    same = same && few[i].R == many[i].R && few[i].T == many[i].T && few[i].K == many[i].K;
    CSG_CHECK(std::abs(csg::Norm(few[i].Center() - csg::Vec3(1, 2, 3)) - 4) < 1e-12, "radius");
    CSG_CHECK(csg::ValidateCamera(few[i], nullptr), "camera %zu invalid", i);
  }
  CSG_CHECK(same, "the first 8 of 16 cameras are not the 8 cameras");
}

void TestDatasetRoundTrip()
{
  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / ("csgSyntheticViews." + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const double center[3] = { 0, 0, 0 }, axis[3] = { 1, 1, 0 };
  const csg::Mesh torus = csg::MakeTorus(center, axis, 0.7, 0.25, 32, 12);
  auto cameras = csg::MakeSphereCameras(12, { 0, 0, 0 }, 3.0, 226, 200, 200);
  std::string error;
  CSG_CHECK(csg::WriteSyntheticViews(torus, cameras, folder.string(), &error), "%s", error.c_str());

  std::vector<csg::Camera> read;
  CSG_CHECK(
    csg::ReadCameraFile((folder / "cameras.json").string(), read, &error), "%s", error.c_str());
  CSG_CHECK(
    read.size() == cameras.size() && read[5].Image == "view005.png" && read[5].R == cameras[5].R,
    "cameras.json");
  std::vector<csg::Silhouette> fromFiles(read.size()), inMemory(cameras.size());
  for (size_t i = 0; i < read.size(); ++i)
  {
    cv::Mat mask;
    CSG_CHECK(csg::ReadSilhouette((folder / read[i].Image).string(), "", csg::SilhouetteOptions(),
                fromFiles[i], &error) &&
        csg::RasterizeMask(torus, cameras[i], mask, &error) &&
        csg::ExtractSilhouette(mask, csg::SilhouetteOptions(), inMemory[i], &error),
      "view %zu: %s", i, error.c_str());
    CSG_CHECK(fromFiles[i].Regions.size() == inMemory[i].Regions.size() &&
        fromFiles[i].Regions[0].Outer == inMemory[i].Regions[0].Outer,
      "view %zu: PNG silhouette differs", i);
  }
  std::filesystem::remove_all(folder);

  // Cones clipped to a box around the object: the box is one more input.
  csg::VisualHullOptions options;
  options.UseBoundingBox = true;
  for (int k = 0; k < 3; ++k)
  {
    options.BoxMin[k] = -1.2;
    options.BoxMax[k] = 1.2;
  }
  options.Boolean.NumberOfThreads = 2;
  const csg::VisualHullResult hull = csg::ComputeVisualHull(read, fromFiles, options);
  CSG_CHECK(hull.Ok, "%s", hull.ErrorMessage.c_str());
  const auto t =
    csgtest::CheckTopology(hull.Hull.Points, hull.Hull.FacetOffsets, hull.Hull.FacetVertices);
  const double ratio = csg::MeshVolume(hull.Hull) / csg::MeshVolume(torus);
  std::printf("torus from files, N=12 + box: volume ratio %.4f, Euler %lld, %lld triangles, "
              "%.3f s\n",
    ratio, (long long)t.EulerCharacteristic(), (long long)hull.Hull.GetNumberOfFacets(),
    hull.Statistics.BooleanSeconds);
  CSG_CHECK(t.IsClosedManifold() && ratio > 0.99 && ratio < 2, "hull from files: ratio %g", ratio);
  CSG_CHECK(hull.Statistics.Cones == 12, "%d cones", hull.Statistics.Cones);

  const csg::VisualHullResult mismatch =
    csg::ComputeVisualHull(read, std::vector<csg::Silhouette>(3), options);
  CSG_CHECK(!mismatch.Ok && mismatch.ErrorMessage == "12 cameras for 3 silhouettes", "%s",
    mismatch.ErrorMessage.c_str());
  auto empty = fromFiles;
  empty[4] = csg::Silhouette();
  const csg::VisualHullResult bad = csg::ComputeVisualHull(read, empty, options);
  CSG_CHECK(!bad.Ok && bad.ErrorMessage == "view 4 (view004.png): the silhouette is empty", "%s",
    bad.ErrorMessage.c_str());
}
}

/** The rope: a closed, outward tube whose strands stay apart, of volume pi rho^2 length. */
void TestTorusKnot()
{
  constexpr double Pi = 3.14159265358979323846, Tube = 0.15;
  constexpr int Segments = 360, Sides = 16;
  const csg::Mesh knot = csg::MakeTorusKnot(2, 3, 1.0, 0.4, Tube, Segments, Sides);
  const auto t = csgtest::CheckTopology(knot.Points, knot.FacetOffsets, knot.FacetVertices);
  CSG_CHECK(t.IsClosedManifold() && t.EulerCharacteristic() == 0, "the knot tube is not a torus");
  // Centreline: ring centres; strands more than a tube diameter apart away from neighbours.
  std::vector<csg::Vec3> centres(Segments);
  double length = 0;
  for (int i = 0; i < Segments; ++i)
  {
    for (int j = 0; j < Sides; ++j)
    {
      centres[i] = centres[i] + (1.0 / Sides) * csg::Vec3(&knot.Points[3 * (i * Sides + j)]);
    }
  }
  double closest = 1e300;
  for (int i = 0; i < Segments; ++i)
  {
    length += csg::Norm(centres[(i + 1) % Segments] - centres[i]);
    for (int j = i + Segments / 8; j < i + Segments - Segments / 8; ++j)
    {
      closest = std::min(closest, csg::Norm(centres[j % Segments] - centres[i]));
    }
  }
  CSG_CHECK(closest > 2.5 * Tube, "strands %.3f apart, tube diameter %.3f", closest, 2 * Tube);
  // The polygonal cross-section has area (Sides / 2) sin(2 pi / Sides) rho^2.
  const double expected = 0.5 * Sides * std::sin(2 * Pi / Sides) * Tube * Tube * length;
  const double volume = csg::MeshVolume(knot);
  CSG_CHECK(
    std::abs(volume / expected - 1) < 0.01, "knot volume %.5f, expected %.5f", volume, expected);
}

int main()
{
  TestRasterizer();
  TestNestedCameras();
  TestDatasetRoundTrip();
  TestTorusKnot();
  return csgtest::Finish("TestSyntheticViews");
}
