// SPDX-License-Identifier: BSD-3-Clause
// The Akl–Toussaint throw-away before hull(): every vertex of the hull of all the points is
// among the candidates, so the hull is the same; on points filling a volume, few remain; on
// points that span no volume, all do. The hull of all the points is CGAL's convex_hull_3.
#include "csgHullCandidates.h"
#include "csgTestCheck.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace
{
using csg::openscad::HullPoint;

std::vector<HullPoint> HullVertices(const std::vector<HullPoint>& points)
{
  CGAL::Surface_mesh<HullPoint> hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  std::vector<HullPoint> vertices(hull.points().begin(), hull.points().end());
  std::sort(vertices.begin(), vertices.end());
  return vertices;
}

/** The candidates keep every hull vertex; returns how many candidates there are. */
size_t Check(const char* name, const std::vector<HullPoint>& points)
{
  const std::vector<HullPoint> candidates = csg::openscad::HullCandidates(points);
  CSG_CHECK(HullVertices(candidates) == HullVertices(points), "%s: the same hull", name);
  std::vector<HullPoint> sorted = candidates, all = points;
  std::sort(sorted.begin(), sorted.end());
  std::sort(all.begin(), all.end());
  CSG_CHECK(std::includes(all.begin(), all.end(), sorted.begin(), sorted.end()),
    "%s: candidates are input points", name);
  std::printf("%s: %zu of %zu points remain\n", name, candidates.size(), points.size());
  return candidates.size();
}
}

int main()
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::normal_distribution<double> normal;
  const size_t n = 20000;

  std::vector<HullPoint> cube, ball, sphere;
  for (size_t k = 0; k < n; ++k)
  {
    cube.emplace_back(uniform(rng), uniform(rng), uniform(rng));
    const double x = normal(rng), y = normal(rng), z = normal(rng);
    ball.emplace_back(x, y, z);
    const double r = std::sqrt(x * x + y * y + z * z);
    sphere.emplace_back(x / r, y / r, z / r);
  }
  // Filling a volume, the inner polytope holds most of them.
  CSG_CHECK(Check("cube", cube) < n / 10, "cube: most points thrown away");
  CSG_CHECK(Check("gaussian", ball) < n / 2, "gaussian: most points thrown away");
  // On a sphere every point is a hull vertex.
  Check("sphere", sphere);

  // A lattice: its faces hold points on the inner polytope's faces (kept: not strictly
  // inside), the hull has its 8 corners only.
  std::vector<HullPoint> lattice;
  for (int i = 0; i < 9; ++i)
  {
    for (int j = 0; j < 9; ++j)
    {
      for (int k = 0; k < 9; ++k)
      {
        lattice.emplace_back(i, j, k);
      }
    }
  }
  Check("lattice", lattice);
  CSG_CHECK(HullVertices(csg::openscad::HullCandidates(lattice)).size() == 8, "lattice: 8 corners");

  // No volume: a square of points, and repeated points.
  std::vector<HullPoint> flat;
  for (int i = 0; i < 5; ++i)
  {
    for (int j = 0; j < 5; ++j)
    {
      flat.emplace_back(i, j, 0.5);
    }
  }
  CSG_CHECK(csg::openscad::HullCandidates(flat).size() == flat.size(), "flat: all points kept");
  const std::vector<HullPoint> same(100, HullPoint(1, 2, 3));
  CSG_CHECK(csg::openscad::HullCandidates(same).size() == same.size(), "one point: kept");
  CSG_CHECK(csg::openscad::HullCandidates({}).empty(), "no points");
  return csgtest::Finish("TestHullCandidates");
}
