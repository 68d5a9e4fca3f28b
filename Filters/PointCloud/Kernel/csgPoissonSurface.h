// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgPoissonSurface_h
#define csgPoissonSurface_h

#include "csgMesh.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace csg
{
/** A scan: points, and their outward normals where the scanner or a mesh gave them. */
struct OrientedCloud
{
  std::vector<double> Points;  // x0 y0 z0 x1 y1 z1 ...
  std::vector<double> Normals; // as many as Points, or empty: estimated

  int64_t GetNumberOfPoints() const { return static_cast<int64_t>(Points.size() / 3); }
};

struct PoissonSurfaceOptions
{
  /** The octree's depth: the surface resolves features down to the cloud's box over 2^Depth. */
  int Depth = 8;
  /** Neighbours of each point whose plane gives its normal, when the cloud has none. */
  int NormalNeighbours = 16;
  /**
   * Where estimated normals point from: toward the sensor for a depth frame (ViewpointSet),
   * else away from the cloud's centroid, which is outward on a scan all round a star-shaped
   * object.
   */
  bool ViewpointSet = false;
  std::array<double, 3> Viewpoint{ { 0, 0, 0 } };
  int NumberOfThreads = 0; // 0: all hardware threads
  /** Called with a fraction in [0, 1]; returning false aborts (the result is then empty). */
  std::function<bool(double)> Progress;
};

struct PoissonSurfaceStatistics
{
  bool NormalsEstimated = false;
  int64_t PoissonTriangles = 0;     // as reconstructed, before cleaning
  int64_t RemovedComponents = 0;    // pieces other than the largest, left out
  int64_t RemovedTriangles = 0;     // their triangles and those of no area
  int64_t FilledHoles = 0;          // holes the reconstruction left, triangulated
  double NormalsSeconds = 0;        // NormalEstimation
  double ReconstructionSeconds = 0; // Poisson
  double CleaningSeconds = 0;       // to one closed, outward, non-self-intersecting shell
};

struct PoissonSurfaceResult
{
  bool Ok = false;
  std::string ErrorMessage; // set when Ok is false
  Mesh Surface;             // triangles, counter-clockwise from outside
  PoissonSurfaceStatistics Statistics;
};

/**
 * A closed solid from a scan, made a valid input of the exact boolean: normals estimated with
 * PCL (NormalEstimationOMP on the nearest neighbours) where the cloud has none, PCL's Poisson
 * reconstruction (Kazhdan, Bolitho, Hoppe 2006) of the indicator function, then the solid
 * cleaned with CGAL's polygon mesh processing (CleanToSolid).
 */
PoissonSurfaceResult ReconstructPoissonSurface(
  const OrientedCloud& cloud, const PoissonSurfaceOptions& options);

/**
 * The largest connected piece of a triangle soup as one closed, outward-oriented mesh with no
 * self-intersection (CGAL: soup repair and orientation, components, holes filled, exact
 * self-intersection test); otherwise a message saying what is wrong. `statistics` counts what
 * was left out and filled in.
 */
std::string CleanToSolid(const Mesh& soup, Mesh& solid, PoissonSurfaceStatistics& statistics);
}

#endif
