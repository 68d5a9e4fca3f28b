// SPDX-License-Identifier: BSD-3-Clause
#include "csgSilhouette.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

std::string Coordinate(double x)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", x);
  return text;
}

cv::Mat Morphology(const cv::Mat& mask, int operation, int size)
{
  if (size < 2)
  {
    return mask;
  }
  cv::Mat out;
  cv::morphologyEx(
    mask, out, operation, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size)));
  return out;
}

double Orient(
  const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/** The loop of a contour traced on the corner grid (see CornerGrid), in pixel coordinates,
 * without corners on a straight line (the cap tessellation would make them zero-area
 * triangles), oriented as asked. */
PixelLoop Simplify(const std::vector<cv::Point>& contour, double tolerance, bool positive)
{
  std::vector<cv::Point> points;
  if (tolerance > 0)
  {
    cv::approxPolyDP(contour, points, 2 * tolerance, true);
  }
  else
  {
    points = contour;
  }
  PixelLoop loop;
  for (const cv::Point& p : points)
  {
    loop.push_back({ 0.5 * p.x - 0.5, 0.5 * p.y - 0.5 });
  }
  for (bool removed = true; removed && loop.size() > 2;)
  {
    removed = false;
    for (size_t i = 0; i < loop.size() && loop.size() > 2; ++i)
    {
      const size_t n = loop.size();
      if (Orient(loop[(i + n - 1) % n], loop[i], loop[(i + 1) % n]) == 0)
      {
        loop.erase(loop.begin() + i);
        removed = true;
      }
    }
  }
  if ((SignedArea(loop) > 0) != positive)
  {
    std::reverse(loop.begin(), loop.end());
  }
  return loop;
}

/**
 * The mask sampled at pixel centres and corners: grid point (I, J) is pixel position
 * (I / 2 - 0.5, J / 2 - 0.5), set where a closed object pixel square [i - 0.5, i + 0.5] x
 * [j - 0.5, j + 0.5] covers it. Contours traced on it run along the pixel squares' outline,
 * half a pixel outside the boundary pixel centres: the outline midway between object and
 * background samples, an unbiased estimate of the object's true outline.
 */
cv::Mat CornerGrid(const cv::Mat& mask)
{
  cv::Mat grid = cv::Mat::zeros(2 * mask.rows + 1, 2 * mask.cols + 1, CV_8UC1);
  for (int j = 0; j < mask.rows; ++j)
  {
    const uint8_t* in = mask.ptr<uint8_t>(j);
    uint8_t* out = grid.ptr<uint8_t>(2 * j + 1);
    for (int i = 0; i < mask.cols; ++i)
    {
      out[2 * i + 1] = in[i] ? 255 : 0;
    }
  }
  // A 3x3 maximum reaches from each centre sample to its square's edges and corners only.
  cv::dilate(grid, grid, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  return grid;
}

struct Segment
{
  std::array<double, 2> a, b;
  size_t loop, index; // index-th edge of the loop
};

bool OnSegment(
  const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& p)
{
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
    std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
}

/** Closed segments meet (touching included); `where` is a point they share, or a corner near
 * it where they cross. Exact: contour points are multiples of half a pixel. */
bool Meet(const Segment& s, const Segment& t, std::array<double, 2>& where)
{
  const double d1 = Orient(s.a, s.b, t.a), d2 = Orient(s.a, s.b, t.b);
  const double d3 = Orient(t.a, t.b, s.a), d4 = Orient(t.a, t.b, s.b);
  const std::array<double, 2>* touch = (d1 == 0 && OnSegment(s.a, s.b, t.a)) ? &t.a
    : (d2 == 0 && OnSegment(s.a, s.b, t.b))                                  ? &t.b
    : (d3 == 0 && OnSegment(t.a, t.b, s.a))                                  ? &s.a
    : (d4 == 0 && OnSegment(t.a, t.b, s.b))                                  ? &s.b
                                                                             : nullptr;
  const bool cross =
    ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
  where = touch ? *touch : t.a;
  return touch || cross;
}

/** A point where two loops, or two non-consecutive edges of one loop, meet; false if none.
 * Sweep over u: only segments whose u ranges overlap are compared. */
bool FindContact(const std::vector<const PixelLoop*>& loops, std::array<double, 2>& where)
{
  std::vector<Segment> segments;
  for (size_t l = 0; l < loops.size(); ++l)
  {
    const PixelLoop& loop = *loops[l];
    for (size_t i = 0; i < loop.size(); ++i)
    {
      segments.push_back({ loop[i], loop[(i + 1) % loop.size()], l, i });
    }
  }
  const auto low = [](const Segment& s) { return std::min(s.a[0], s.b[0]); };
  std::sort(segments.begin(), segments.end(),
    [&](const Segment& s, const Segment& t) { return low(s) < low(t); });
  for (size_t i = 0; i < segments.size(); ++i)
  {
    const Segment& s = segments[i];
    const double high = std::max(s.a[0], s.b[0]);
    for (size_t j = i + 1; j < segments.size() && low(segments[j]) <= high; ++j)
    {
      const Segment& t = segments[j];
      if (s.loop == t.loop)
      {
        // Consecutive edges share one corner; that contact is the polygon itself.
        const size_t n = loops[s.loop]->size();
        const bool next = (s.index + 1) % n == t.index, previous = (t.index + 1) % n == s.index;
        if (next || previous)
        {
          const auto& shared = next ? s.b : s.a;
          const auto& far1 = next ? s.a : s.b;
          const auto& far2 = next ? t.b : t.a;
          // Folding back onto itself is a contact; a straight or turning corner is not.
          if (n > 2 &&
            !(Orient(far1, shared, far2) == 0 &&
              (far2[0] - shared[0]) * (far1[0] - shared[0]) +
                  (far2[1] - shared[1]) * (far1[1] - shared[1]) >
                0))
          {
            continue;
          }
          where = shared;
          return true;
        }
      }
      if (Meet(s, t, where))
      {
        return true;
      }
    }
  }
  return false;
}

/** Regions of the contours at one tolerance; false with the contact point if loops meet. */
bool BuildRegions(const std::vector<std::vector<cv::Point>>& contours,
  const std::vector<cv::Vec4i>& hierarchy, const SilhouetteOptions& options, double tolerance,
  std::vector<SilhouetteRegion>& regions, std::array<double, 2>& contact)
{
  regions.clear();
  for (size_t c = 0; c < contours.size(); ++c)
  {
    if (hierarchy[c][3] >= 0)
    {
      continue; // a hole: collected with its parent
    }
    SilhouetteRegion region;
    region.Outer = Simplify(contours[c], tolerance, true);
    if (region.Outer.size() < 3 || SignedArea(region.Outer) < options.MinimumArea)
    {
      continue;
    }
    for (int h = hierarchy[c][2]; h >= 0; h = hierarchy[h][0])
    {
      PixelLoop hole = Simplify(contours[h], tolerance, false);
      if (hole.size() >= 3 && -SignedArea(hole) >= options.MinimumArea)
      {
        region.Holes.push_back(std::move(hole));
      }
    }
    regions.push_back(std::move(region));
  }
  std::vector<const PixelLoop*> loops;
  for (const SilhouetteRegion& region : regions)
  {
    loops.push_back(&region.Outer);
    for (const PixelLoop& hole : region.Holes)
    {
      loops.push_back(&hole);
    }
  }
  return !FindContact(loops, contact);
}
}

double SignedArea(const PixelLoop& loop)
{
  double twice = 0;
  for (size_t i = 0, n = loop.size(); i < n; ++i)
  {
    const auto &p = loop[i], &q = loop[(i + 1) % n];
    twice += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * twice;
}

bool SilhouetteContains(const Silhouette& silhouette, double u, double v)
{
  bool inside = false;
  const auto cross = [&](const PixelLoop& loop) {
    for (size_t i = 0, n = loop.size(); i < n; ++i)
    {
      const auto &p = loop[i], &q = loop[(i + 1) % n];
      if ((p[1] > v) != (q[1] > v) && u < p[0] + (v - p[1]) * (q[0] - p[0]) / (q[1] - p[1]))
      {
        inside = !inside;
      }
    }
  };
  for (const SilhouetteRegion& region : silhouette.Regions)
  {
    cross(region.Outer);
    std::for_each(region.Holes.begin(), region.Holes.end(), cross);
  }
  return inside;
}

cv::Mat SilhouetteMask(
  const cv::Mat& image, const cv::Mat& background, const SilhouetteOptions& options)
{
  cv::Mat grey;
  if (!background.empty())
  {
    cv::Mat difference;
    cv::absdiff(image, background, difference);
    // Largest channel difference: an object may differ from the background in one colour only.
    grey = difference.reshape(1, static_cast<int>(difference.total()));
    cv::reduce(grey, grey, 1, cv::REDUCE_MAX);
    grey = grey.reshape(1, image.rows);
  }
  else if (image.channels() == 1)
  {
    grey = image;
  }
  else
  {
    cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  }
  cv::Mat mask;
  cv::threshold(
    grey, mask, options.Threshold, 255, options.Invert ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY);
  return Morphology(
    Morphology(mask, cv::MORPH_OPEN, options.OpenSize), cv::MORPH_CLOSE, options.CloseSize);
}

bool ExtractSilhouette(
  const cv::Mat& mask, const SilhouetteOptions& options, Silhouette& silhouette, std::string* error)
{
  if (mask.empty() || mask.type() != CV_8UC1)
  {
    return Fail("the mask must be a non-empty 8-bit single-channel image", error);
  }
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(CornerGrid(mask), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  silhouette.Width = mask.cols;
  silhouette.Height = mask.rows;
  std::array<double, 2> contact{};
  // approxPolyDP simplifies each contour alone, so neighbouring loops may come to cross:
  // halve the tolerance until they do not, ending with the unsimplified contours.
  for (double tolerance = options.Tolerance;; tolerance *= 0.5)
  {
    if (tolerance < 0.1)
    {
      tolerance = 0;
    }
    if (BuildRegions(contours, hierarchy, options, tolerance, silhouette.Regions, contact))
    {
      return true;
    }
    if (tolerance == 0)
    {
      silhouette.Regions.clear();
      return Fail("the silhouette boundary touches itself at pixel (" + Coordinate(contact[0]) +
          ", " + Coordinate(contact[1]) + ")",
        error);
    }
  }
}
}
