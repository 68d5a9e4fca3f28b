// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgViewCamera_h
#define csgViewCamera_h

#include "csgScene.h"

#include <vector>

namespace csg
{
/**
 * A perspective camera with vtkCamera's matrices, without VTK: the composite projection
 * (world to normalized device coordinates, depth -1 at the near plane, 1 at the far one)
 * that vtkOpenGLCSGMapper hands the traversal shader, in double, row-major.
 */
struct ViewCamera
{
  Vec3 Position, FocalPoint, ViewUp{ 0, 0, 1 };
  double ViewAngle = 30; // vertical, degrees
  double Near = 0.1, Far = 100;

  /** World to normalized device coordinates for an image of this aspect (width / height). */
  void CompositeMatrix(double aspect, double m[16]) const;
  /** Unit direction of projection. */
  Vec3 Direction() const;
};

/**
 * Frames bounds from an oblique direction as vtkRenderer::ResetCamera does (distance
 * radius / sin(angle / 2) from the centre) with z up, the clipping range around the
 * bounding sphere; `azimuth` (degrees) turns the view about z through the centre.
 */
ViewCamera FrameBounds(const Box& bounds, double azimuth);

/** The inverse of a row-major 4x4 matrix; false when it is singular. */
bool InvertMatrix(const double m[16], double inverse[16]);

/**
 * The rays of the traversal shader in double: pixel centres unprojected through the
 * inverse composite matrix at the near (t = 0) and far (t = 1) planes. Returns, per pixel
 * (origin lower left), the primitive the C++ reference traversal hits there, -1 on a miss.
 */
std::vector<int> ReferencePrimitiveIds(
  const Scene& scene, const ViewCamera& camera, int width, int height);
}

#endif
