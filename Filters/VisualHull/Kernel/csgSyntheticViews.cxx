// SPDX-License-Identifier: BSD-3-Clause
#include "csgSyntheticViews.h"

#include <algorithm>
#include <cmath>

namespace csg
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double Halton(int index, int base)
{
  double value = 0, scale = 1.0 / base;
  for (; index > 0; index /= base, scale /= base)
  {
    value += scale * (index % base);
  }
  return value;
}

bool Fail(const std::string& message, std::string* error)
{
  if (error)
  {
    *error = message;
  }
  return false;
}
}

std::vector<Camera> MakeSphereCameras(
  int count, const Vec3& center, double distance, double focalPixels, int width, int height)
{
  std::vector<Camera> cameras;
  for (int i = 0; i < count; ++i)
  {
    // Index 0 of the sequence is the pole of every base: start at 1.
    const double z = 1 - 2 * Halton(i + 1, 2), phi = 2 * Pi * Halton(i + 1, 3);
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    const Vec3 direction(r * std::cos(phi), r * std::sin(phi), z);
    const Vec3 up = std::abs(z) > 0.99 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
    cameras.push_back(
      MakeLookAtCamera(center + distance * direction, center, up, focalPixels, width, height));
  }
  return cameras;
}

Mesh MakeTorusKnot(
  int p, int q, double majorRadius, double minorRadius, double tubeRadius, int segments, int sides)
{
  Mesh mesh;
  for (int i = 0; i < segments; ++i)
  {
    const double s = 2 * Pi * i / segments, cp = std::cos(p * s), sp = std::sin(p * s);
    const double cq = std::cos(q * s), sq = std::sin(q * s), rho = majorRadius + minorRadius * cq;
    const Vec3 centre(rho * cp, rho * sp, minorRadius * sq);
    const Vec3 tangent = Normalized(Vec3(-p * rho * sp - q * minorRadius * sq * cp,
      p * rho * cp - q * minorRadius * sq * sp, q * minorRadius * cq));
    const Vec3 normal(cq * cp, cq * sp, sq); // the torus normal, orthogonal to the tangent
    const Vec3 binormal = Cross(tangent, normal);
    for (int j = 0; j < sides; ++j)
    {
      const double t = 2 * Pi * j / sides;
      const Vec3 x = centre + tubeRadius * (std::cos(t) * normal + std::sin(t) * binormal);
      mesh.AddPoint(x.x, x.y, x.z);
    }
  }
  // Going round the tube turns from the normal towards tangent x normal: counter-clockwise
  // seen from outside is (i, j) -> (i, j + 1) -> (i + 1, j + 1).
  const auto id = [&](int i, int j) { return int64_t(i % segments) * sides + j % sides; };
  for (int i = 0; i < segments; ++i)
  {
    for (int j = 0; j < sides; ++j)
    {
      mesh.AddFacet({ id(i, j), id(i, j + 1), id(i + 1, j + 1) });
      mesh.AddFacet({ id(i, j), id(i + 1, j + 1), id(i + 1, j) });
    }
  }
  return mesh;
}

bool RasterizeMask(const Mesh& mesh, const Camera& camera, cv::Mat& mask, std::string* error)
{
  if (camera.Width <= 0 || camera.Height <= 0)
  {
    return Fail("the camera has no image size", error);
  }
  std::vector<std::array<double, 2>> pixels(mesh.GetNumberOfPoints());
  for (int64_t i = 0; i < mesh.GetNumberOfPoints(); ++i)
  {
    if (!camera.Project(Vec3(&mesh.Points[3 * i]), pixels[i][0], pixels[i][1]))
    {
      return Fail("mesh point " + std::to_string(i) + " is not in front of the camera", error);
    }
  }
  mask = cv::Mat::zeros(camera.Height, camera.Width, CV_8UC1);
  std::vector<double> crossings;
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const int64_t begin = mesh.FacetOffsets[f], n = mesh.FacetOffsets[f + 1] - begin;
    const int64_t* ids = mesh.FacetVertices.data() + begin;
    double top = std::numeric_limits<double>::infinity(), bottom = -top;
    for (int64_t k = 0; k < n; ++k)
    {
      top = std::min(top, pixels[ids[k]][1]);
      bottom = std::max(bottom, pixels[ids[k]][1]);
    }
    const int firstRow = std::max(0, static_cast<int>(std::ceil(top)));
    const int lastRow = std::min(camera.Height - 1, static_cast<int>(std::floor(bottom)));
    for (int row = firstRow; row <= lastRow; ++row)
    {
      // Even-odd crossings of the pixel-centre line v = row; an edge spans [v_low, v_high).
      crossings.clear();
      for (int64_t k = 0; k < n; ++k)
      {
        const auto &a = pixels[ids[k]], &b = pixels[ids[(k + 1) % n]];
        if ((a[1] <= row) != (b[1] <= row))
        {
          crossings.push_back(a[0] + (row - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
        }
      }
      std::sort(crossings.begin(), crossings.end());
      uint8_t* line = mask.ptr<uint8_t>(row);
      for (size_t c = 0; c + 1 < crossings.size(); c += 2)
      {
        const int first = std::max(0, static_cast<int>(std::ceil(crossings[c])));
        const int last = std::min(camera.Width - 1, static_cast<int>(std::floor(crossings[c + 1])));
        for (int column = first; column <= last; ++column)
        {
          line[column] = 255;
        }
      }
    }
  }
  return true;
}
}
