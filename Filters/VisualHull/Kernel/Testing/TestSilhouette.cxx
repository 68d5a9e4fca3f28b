// SPDX-License-Identifier: BSD-3-Clause
// Silhouette extraction: a ring keeps its hole, loops are oriented (outer positive area in the
// (u, v) frame) along the pixel squares' outline, islands in holes are regions of their own,
// threshold / background difference / morphology do what they say, and squares meeting at a
// corner stay one simple polygon.
#include "csgSilhouette.h"
#include "csgTestCheck.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

namespace
{
constexpr double Pi = 3.14159265358979323846;

cv::Mat Ring(int outer, int inner)
{
  cv::Mat image = cv::Mat::zeros(200, 200, CV_8UC1);
  cv::circle(image, { 100, 100 }, outer, 255, cv::FILLED);
  cv::circle(image, { 100, 100 }, inner, 0, cv::FILLED);
  return image;
}

void TestRing()
{
  csg::SilhouetteOptions options;
  options.Tolerance = 0.5;
  csg::Silhouette s;
  std::string error;
  CSG_CHECK(csg::ExtractSilhouette(Ring(60, 25), options, s, &error), "%s", error.c_str());
  CSG_CHECK(s.Width == 200 && s.Height == 200, "size %d x %d", s.Width, s.Height);
  CSG_CHECK(s.Regions.size() == 1, "%zu regions", s.Regions.size());
  if (s.Regions.size() != 1)
  {
    return;
  }
  const csg::SilhouetteRegion r = s.Regions[0];
  CSG_CHECK(r.Holes.size() == 1, "%zu holes", r.Holes.size());
  const double outer = csg::SignedArea(r.Outer),
               hole = r.Holes.empty() ? 0 : csg::SignedArea(r.Holes[0]);
  // Polygons on the pixel squares' outline: the area is the pixel count, up to simplification.
  const double pixels = cv::countNonZero(Ring(60, 25));
  CSG_CHECK(
    std::abs(outer + hole - pixels) < 0.01 * pixels, "area %g for %g pixels", outer + hole, pixels);
  CSG_CHECK(std::abs(outer - Pi * 60 * 60) < 0.01 * outer, "outer area %g", outer);
  CSG_CHECK(std::abs(-hole - Pi * 25 * 25) < 0.03 * -hole, "hole area %g", hole);
  CSG_CHECK(outer > 0 && hole < 0, "orientation: outer %g, hole %g", outer, hole);
  CSG_CHECK(!csg::SilhouetteContains(s, 100, 100), "the hole is inside");
  CSG_CHECK(csg::SilhouetteContains(s, 140, 100) && csg::SilhouetteContains(s, 100, 57),
    "the ring is outside");
  CSG_CHECK(!csg::SilhouetteContains(s, 5, 5) && !csg::SilhouetteContains(s, 100, 165),
    "the background is inside");

  // The raw contour (tolerance 0) runs along pixel edges, cutting concave corners by a
  // quarter pixel: corners at multiples of half a pixel, area the pixel count + 1/8 per cut.
  options.Tolerance = 0;
  CSG_CHECK(csg::ExtractSilhouette(Ring(60, 25), options, s, &error), "%s", error.c_str());
  bool halfPixels = true;
  for (const auto& p : s.Regions.at(0).Outer)
  {
    halfPixels = halfPixels && std::fmod(2 * p[0], 1.0) == 0 && std::fmod(2 * p[1], 1.0) == 0;
  }
  CSG_CHECK(halfPixels, "raw contour corners are not on the half-pixel grid");
  const double rawArea =
    csg::SignedArea(s.Regions[0].Outer) + csg::SignedArea(s.Regions[0].Holes.at(0));
  const double corners = s.Regions[0].Outer.size() + s.Regions[0].Holes[0].size();
  CSG_CHECK(rawArea >= pixels && rawArea <= pixels + corners / 8, "raw area %g for %g pixels",
    rawArea, pixels);
  CSG_CHECK(s.Regions[0].Outer.size() > r.Outer.size(), "approxPolyDP kept %zu of %zu corners",
    r.Outer.size(), s.Regions[0].Outer.size());
}

void TestIslandAndSpeck()
{
  cv::Mat image = Ring(60, 30);
  cv::circle(image, { 100, 100 }, 10, 255, cv::FILLED);      // island in the hole
  cv::rectangle(image, { 5, 5 }, { 8, 8 }, 255, cv::FILLED); // 4x4 speck
  csg::SilhouetteOptions options;
  csg::Silhouette s;
  std::string error;
  CSG_CHECK(csg::ExtractSilhouette(image, options, s, &error), "%s", error.c_str());
  CSG_CHECK(s.Regions.size() == 3, "ring, island, speck: %zu regions", s.Regions.size());
  CSG_CHECK(
    csg::SilhouetteContains(s, 100, 100) && !csg::SilhouetteContains(s, 100, 120), "island / hole");
  options.OpenSize = 7;
  CSG_CHECK(
    csg::ExtractSilhouette(csg::SilhouetteMask(image, cv::Mat(), options), options, s, &error),
    "%s", error.c_str());
  CSG_CHECK(s.Regions.size() == 2, "opening kept %zu regions", s.Regions.size());
  CSG_CHECK(!csg::SilhouetteContains(s, 6.5, 6.5), "speck survived the opening");

  // A one-pixel crack closes under a closing.
  cv::Mat cracked = Ring(60, 30);
  cv::line(cracked, { 100, 100 }, { 199, 100 }, 0, 1);
  options = csg::SilhouetteOptions();
  options.CloseSize = 5;
  CSG_CHECK(
    csg::ExtractSilhouette(csg::SilhouetteMask(cracked, cv::Mat(), options), options, s, &error),
    "%s", error.c_str());
  CSG_CHECK(s.Regions.size() == 1 && s.Regions[0].Holes.size() == 1, "crack not closed");
}

void TestThresholdAndBackground()
{
  // Dark object on a light, noisy colour background, then the same by background difference.
  cv::Mat background(200, 200, CV_8UC3);
  cv::randu(background, 150, 250);
  cv::Mat image = background.clone();
  cv::rectangle(image, { 50, 60 }, { 149, 139 }, cv::Scalar(20, 30, 40), cv::FILLED);
  csg::SilhouetteOptions options;
  options.Threshold = 100;
  options.Invert = true;
  cv::Mat mask = csg::SilhouetteMask(image, cv::Mat(), options);
  CSG_CHECK(
    cv::countNonZero(mask) == 100 * 80, "inverted threshold: %d pixels", cv::countNonZero(mask));
  options.Invert = false;
  options.Threshold = 60;
  mask = csg::SilhouetteMask(image, background, options);
  CSG_CHECK(
    cv::countNonZero(mask) == 100 * 80, "background difference: %d pixels", cv::countNonZero(mask));

  // Through files, as the pipeline reads them.
  cv::imwrite("TestSilhouette.image.png", image);
  cv::imwrite("TestSilhouette.background.png", background);
  csg::Silhouette s;
  std::string error;
  CSG_CHECK(csg::ReadSilhouette(
              "TestSilhouette.image.png", "TestSilhouette.background.png", options, s, &error),
    "%s", error.c_str());
  CSG_CHECK(s.Regions.size() == 1 && s.Regions[0].Outer.size() == 4 &&
      csg::SignedArea(s.Regions[0].Outer) == 100.0 * 80.0,
    "rectangle silhouette");
  CSG_CHECK(!csg::ReadSilhouette("no-such.png", "", options, s, &error) &&
      error == "no-such.png: cannot read the image",
    "missing image: %s", error.c_str());
  std::remove("TestSilhouette.image.png");
  std::remove("TestSilhouette.background.png");
}

void TestCornerContact()
{
  // Two squares meeting at one pixel corner: a contour through pixel centres would pass twice
  // through the shared corner, which no 2-manifold cone can follow; the outline keeps a neck.
  cv::Mat image = cv::Mat::zeros(100, 100, CV_8UC1);
  cv::rectangle(image, { 20, 20 }, { 49, 49 }, 255, cv::FILLED);
  cv::rectangle(image, { 50, 50 }, { 79, 79 }, 255, cv::FILLED);
  csg::Silhouette s;
  std::string error;
  csg::SilhouetteOptions options;
  options.Tolerance = 0;
  CSG_CHECK(csg::ExtractSilhouette(image, options, s, &error), "%s", error.c_str());
  CSG_CHECK(s.Regions.size() == 1 && s.Regions[0].Outer.size() == 10 &&
      csg::SignedArea(s.Regions[0].Outer) == 1800.25,
    "corner contact: %zu regions", s.Regions.size());
  CSG_CHECK(csg::SilhouetteContains(s, 49.5, 49.5), "the neck is cut");
}
}

int main()
{
  TestRing();
  TestIslandAndSpeck();
  TestThresholdAndBackground();
  TestCornerContact();
  return csgtest::Finish("TestSilhouette");
}
