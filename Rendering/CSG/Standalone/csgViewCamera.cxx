// SPDX-License-Identifier: BSD-3-Clause
#include "csgViewCamera.h"

#include "csgTraversal.h"

#include <cmath>
#include <utility>

namespace csg
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

void Multiply(const double a[16], const double b[16], double out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      double sum = 0;
      for (int k = 0; k < 4; ++k)
      {
        sum += a[4 * r + k] * b[4 * k + c];
      }
      out[4 * r + c] = sum;
    }
  }
}

Vec3 Unproject(const double inverse[16], double x, double y, double z)
{
  const double in[4] = { x, y, z, 1 };
  double out[4];
  for (int r = 0; r < 4; ++r)
  {
    out[r] = inverse[4 * r] * in[0] + inverse[4 * r + 1] * in[1] + inverse[4 * r + 2] * in[2] +
      inverse[4 * r + 3] * in[3];
  }
  return Vec3(out[0] / out[3], out[1] / out[3], out[2] / out[3]);
}
}

Vec3 ViewCamera::Direction() const
{
  return Normalized(this->FocalPoint - this->Position);
}

void ViewCamera::CompositeMatrix(double aspect, double m[16]) const
{
  // vtkCamera's view transform (a look-at) ...
  const Vec3 forward = this->Direction();
  const Vec3 right = Normalized(Cross(forward, this->ViewUp));
  const Vec3 up = Cross(right, forward);
  const double view[16] = { right.x, right.y, right.z, -Dot(right, this->Position), up.x, up.y,
    up.z, -Dot(up, this->Position), -forward.x, -forward.y, -forward.z,
    Dot(forward, this->Position), 0, 0, 0, 1 };
  // ... and its perspective projection (vtkPerspectiveTransform::SetupCamera, depth -1 to 1).
  const double f = 1.0 / std::tan(0.5 * this->ViewAngle * Pi / 180.0);
  const double n = this->Near, d = this->Far;
  const double projection[16] = { f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, -(d + n) / (d - n),
    -2 * d * n / (d - n), 0, 0, -1, 0 };
  Multiply(projection, view, m);
}

ViewCamera FrameBounds(const Box& bounds, double azimuth)
{
  const double angle = 30.0;
  const double radius = 0.5 * Norm(bounds.hi - bounds.lo);
  const double distance = radius / std::sin(0.5 * angle * Pi / 180.0);
  const double a = azimuth * Pi / 180.0;
  const Vec3 oblique = Normalized(Vec3(-1, 1.2, -0.8)); // the ray-tracing benchmark's view
  const Vec3 forward(std::cos(a) * oblique.x - std::sin(a) * oblique.y,
    std::sin(a) * oblique.x + std::cos(a) * oblique.y, oblique.z);
  ViewCamera camera;
  camera.FocalPoint = bounds.Center();
  camera.Position = camera.FocalPoint - distance * forward;
  camera.ViewAngle = angle;
  camera.Far = distance + 1.01 * radius;
  camera.Near = std::max(distance - 1.01 * radius, 1e-3 * camera.Far);
  return camera;
}

bool InvertMatrix(const double m[16], double inverse[16])
{
  // Gauss-Jordan with partial pivoting on [m | I].
  double a[4][8];
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      a[r][c] = m[4 * r + c];
      a[r][c + 4] = r == c ? 1 : 0;
    }
  }
  for (int c = 0; c < 4; ++c)
  {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
    {
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c]))
      {
        pivot = r;
      }
    }
    if (a[pivot][c] == 0)
    {
      return false;
    }
    std::swap(a[c], a[pivot]);
    const double scale = 1.0 / a[c][c];
    for (double& v : a[c])
    {
      v *= scale;
    }
    for (int r = 0; r < 4; ++r)
    {
      if (r != c && a[r][c] != 0)
      {
        const double factor = a[r][c];
        for (int k = 0; k < 8; ++k)
        {
          a[r][k] -= factor * a[c][k];
        }
      }
    }
  }
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      inverse[4 * r + c] = a[r][c + 4];
    }
  }
  return true;
}

std::vector<int> ReferencePrimitiveIds(
  const Scene& scene, const ViewCamera& camera, int width, int height)
{
  double composite[16], inverse[16];
  camera.CompositeMatrix(static_cast<double>(width) / height, composite);
  std::vector<int> ids(static_cast<size_t>(width) * height, -1);
  if (!InvertMatrix(composite, inverse))
  {
    return ids;
  }
  TraversalStacks stacks;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const double x = 2 * (i + 0.5) / width - 1, y = 2 * (j + 0.5) / height - 1;
      const Vec3 nearPoint = Unproject(inverse, x, y, -1), farPoint = Unproject(inverse, x, y, 1);
      const Hit hit = Traverse(scene, Ray{ nearPoint, farPoint - nearPoint }, 0, stacks).Nearest;
      if (hit.State != HitState::Miss && hit.T <= 1)
      {
        ids[i + static_cast<size_t>(j) * width] = hit.Primitive;
      }
    }
  }
  return ids;
}
}
