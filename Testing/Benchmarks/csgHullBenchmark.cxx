// SPDX-License-Identifier: BSD-3-Clause
// OpenSCAD's hull() of 10^6 points (issue 13: at most 0.5 s on 2 threads): vtkCSG's path
// (the Akl–Toussaint throw-away, CGAL's convex_hull_3 on what remains, the faces joined and
// triangulated again) against convex_hull_3 on all the points, its peer, in the same run.
// Points in a cube, Gaussian, and on a sphere (every point a vertex: no throw-away helps).
// A program, not a test. usage: csgHullBenchmark [--points N] [--threads T] [--no-sphere]
#include "csgOpenSCADMeshNodes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <sys/resource.h>

namespace
{
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
constexpr double TargetSeconds = 0.5;

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<double> Points(const std::string& shape, size_t n)
{
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::normal_distribution<double> normal;
  std::vector<double> xyz;
  xyz.reserve(3 * n);
  for (size_t k = 0; k < n; ++k)
  {
    double p[3];
    for (double& c : p)
    {
      c = shape == "cube" ? uniform(rng) : normal(rng);
    }
    const double r = shape == "sphere" ? std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) : 1;
    xyz.insert(xyz.end(), { p[0] / r, p[1] / r, p[2] / r });
  }
  return xyz;
}
}

int main(int argc, char** argv)
{
  size_t n = 1000000;
  int threads = 2;
  bool sphere = true;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--points") && i + 1 < argc)
    {
      n = std::stoul(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
    {
      threads = std::stoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--no-sphere"))
    {
      sphere = false;
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--points N] [--threads T] [--no-sphere]\n", argv[0]);
      return 2;
    }
  }
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
  std::printf("hull() of %zu points, %d threads\n", n, threads);
  std::printf("%-8s %10s %10s %8s %10s\n", "points", "vtkcsg s", "CGAL s", "ratio", "vertices");
  bool pass = true;
  for (const std::string shape : { "cube", "gaussian", "sphere" })
  {
    if (shape == "sphere" && !sphere)
    {
      continue;
    }
    const std::vector<double> xyz = Points(shape, n);
    double start = Now();
    const auto hull = csg::openscad::ConvexHull(xyz);
    const double ours = Now() - start;

    std::vector<Point> points;
    for (size_t k = 0; k < xyz.size(); k += 3)
    {
      points.emplace_back(xyz[k], xyz[k + 1], xyz[k + 2]);
    }
    start = Now();
    CGAL::Surface_mesh<Point> peer;
    CGAL::convex_hull_3(points.begin(), points.end(), peer);
    const double cgal = Now() - start;
    const long long vertices =
      hull ? static_cast<long long>(hull->Polygons().GetNumberOfPoints()) : 0;
    std::printf("%-8s %10.4f %10.4f %7.2fx %10lld%s\n", shape.c_str(), ours, cgal, cgal / ours,
      vertices,
      vertices == static_cast<long long>(peer.number_of_vertices()) ? "" : "  VERTICES DIFFER");
    if (shape != "sphere")
    {
      pass = pass && ours <= TargetSeconds;
    }
  }
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak memory %.1f MiB\n", usage.ru_maxrss / 1024.0);
  std::printf("target (issue 13): hull of 10^6 points in a volume at most %.1f s: %s\n",
    TargetSeconds, pass ? "PASS" : "FAIL");
  return 0;
}
