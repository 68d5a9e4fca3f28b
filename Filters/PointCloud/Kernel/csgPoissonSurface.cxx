// SPDX-License-Identifier: BSD-3-Clause
// Scan to solid, the PCL stages: oriented normals where the cloud has none, then Poisson
// reconstruction; CleanToSolid (csgSolidCleaning.cxx) makes the result a boolean input.
#include "csgPoissonSurface.h"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/poisson.h>

#include <chrono>
#include <cmath>
#include <thread>

namespace csg
{
namespace
{
double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool Finite(const double* v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/** The cloud's finite points (with their normals, when given and not zero) for PCL. */
pcl::PointCloud<pcl::PointNormal>::Ptr ToPCL(const OrientedCloud& cloud)
{
  auto points = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  const bool normals = !cloud.Normals.empty();
  for (int64_t i = 0; i < cloud.GetNumberOfPoints(); ++i)
  {
    const double* p = &cloud.Points[3 * i];
    const double* n = normals ? &cloud.Normals[3 * i] : nullptr;
    if (!Finite(p) || (n && (!Finite(n) || (n[0] == 0 && n[1] == 0 && n[2] == 0))))
    {
      continue;
    }
    pcl::PointNormal point;
    point.x = static_cast<float>(p[0]);
    point.y = static_cast<float>(p[1]);
    point.z = static_cast<float>(p[2]);
    point.normal_x = n ? static_cast<float>(n[0]) : 0.0f;
    point.normal_y = n ? static_cast<float>(n[1]) : 0.0f;
    point.normal_z = n ? static_cast<float>(n[2]) : 0.0f;
    points->push_back(point);
  }
  return points;
}

/**
 * Each point's normal from the plane through its nearest neighbours, pointed toward the
 * viewpoint, or away from the centroid without one; false where a point has too few
 * neighbours to make a plane (PCL gives NaN there).
 */
bool EstimateNormals(
  pcl::PointCloud<pcl::PointNormal>& points, const PoissonSurfaceOptions& options, int threads)
{
  pcl::NormalEstimationOMP<pcl::PointNormal, pcl::PointNormal> estimation(threads);
  estimation.setInputCloud(points.makeShared());
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
  estimation.setKSearch(options.NormalNeighbours);
  Eigen::Vector4f centroid = Eigen::Vector4f::Zero();
  pcl::compute3DCentroid(points, centroid);
  const bool outward = !options.ViewpointSet;
  if (outward)
  {
    estimation.setViewPoint(centroid[0], centroid[1], centroid[2]);
  }
  else
  {
    estimation.setViewPoint(static_cast<float>(options.Viewpoint[0]),
      static_cast<float>(options.Viewpoint[1]), static_cast<float>(options.Viewpoint[2]));
  }
  pcl::PointCloud<pcl::PointNormal> normals;
  estimation.compute(normals);
  for (size_t i = 0; i < points.size(); ++i)
  {
    const float sign = outward ? -1.0f : 1.0f; // PCL points them toward the viewpoint
    if (!std::isfinite(normals[i].normal_x))
    {
      return false;
    }
    points[i].normal_x = sign * normals[i].normal_x;
    points[i].normal_y = sign * normals[i].normal_y;
    points[i].normal_z = sign * normals[i].normal_z;
  }
  return true;
}
}

PoissonSurfaceResult ReconstructPoissonSurface(
  const OrientedCloud& cloud, const PoissonSurfaceOptions& options)
{
  PoissonSurfaceResult result;
  auto& statistics = result.Statistics;
  const auto proceed = [&](double fraction) {
    if (options.Progress && !options.Progress(fraction))
    {
      result.ErrorMessage = "aborted";
      return false;
    }
    return true;
  };
  if (!cloud.Normals.empty() && cloud.Normals.size() != cloud.Points.size())
  {
    result.ErrorMessage = "the cloud has " + std::to_string(cloud.Normals.size() / 3) +
      " normals for " + std::to_string(cloud.GetNumberOfPoints()) + " points";
    return result;
  }
  if (options.Depth < 1 || options.Depth > 12 || options.NormalNeighbours < 3)
  {
    result.ErrorMessage = "a depth from 1 to 12 and at least 3 normal neighbours are needed";
    return result;
  }
  pcl::PointCloud<pcl::PointNormal>::Ptr points = ToPCL(cloud);
  if (points->size() <= static_cast<size_t>(options.NormalNeighbours))
  {
    result.ErrorMessage = "the cloud has " + std::to_string(points->size()) +
      " usable points (finite, with a normal where normals are given): too few for a surface";
    return result;
  }
  const int threads = options.NumberOfThreads > 0
    ? options.NumberOfThreads
    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!proceed(0))
  {
    return result;
  }

  auto start = std::chrono::steady_clock::now();
  if (cloud.Normals.empty())
  {
    statistics.NormalsEstimated = true;
    if (!EstimateNormals(*points, options, threads))
    {
      result.ErrorMessage = "some points have fewer than 3 distinct neighbours among their " +
        std::to_string(options.NormalNeighbours) + " nearest: no normal can be estimated there";
      return result;
    }
  }
  statistics.NormalsSeconds = SecondsSince(start);
  if (!proceed(0.2))
  {
    return result;
  }

  start = std::chrono::steady_clock::now();
  pcl::Poisson<pcl::PointNormal> poisson;
  poisson.setDepth(options.Depth);
  poisson.setThreads(threads);
  poisson.setManifold(true);
  poisson.setOutputPolygons(false);
  poisson.setInputCloud(points);
  pcl::PointCloud<pcl::PointNormal> vertices;
  std::vector<pcl::Vertices> triangles;
  poisson.reconstruct(vertices, triangles);
  statistics.ReconstructionSeconds = SecondsSince(start);
  statistics.PoissonTriangles = static_cast<int64_t>(triangles.size());
  if (!proceed(0.8))
  {
    return result;
  }

  Mesh soup;
  for (const auto& v : vertices)
  {
    soup.AddPoint(v.x, v.y, v.z);
  }
  for (const auto& triangle : triangles)
  {
    soup.AddFacet(triangle.vertices.begin(), triangle.vertices.end());
  }
  start = std::chrono::steady_clock::now();
  result.ErrorMessage = CleanToSolid(soup, result.Surface, statistics);
  statistics.CleaningSeconds = SecondsSince(start);
  result.Ok = result.ErrorMessage.empty() && proceed(1);
  if (!result.Ok)
  {
    result.Surface = Mesh();
  }
  return result;
}
}
