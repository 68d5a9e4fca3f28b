// SPDX-License-Identifier: BSD-3-Clause
// The visual hull case of the QuickCSG paper (§9.1, the knotted rope "H"): the polyhedral
// hull (all viewing cones in one n-ary intersection) against voxel carving on a sparse
// OpenVDB grid at several resolutions, for N = 8, 16, 32, 42, 68 views. A program, not a test:
//
//   csgVisualHullBenchmark [--size PX] [--threads N] [--views 8,16,...] [--voxels 64,128,...]
//
// Accuracy is measured against the true surface (the rope mesh): the symmetric Hausdorff
// distance between point samples of one surface and the other surface, and the volume ratio.
// "Matched" voxel carving is the coarsest grid whose Hausdorff distance is within 5% of the
// polyhedral hull's and whose volume is no further from the rope's (the Hausdorff distance
// alone is set by the concavities no view sees, the same for both); its time and size are
// printed as ratios to the polyhedral hull's.
#include "csgSyntheticViews.h"
#include "csgTestRandom.h"
#include "csgVisualHull.h"
#include "csgVoxelCarving.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using csg::Vec3;

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Triangle
{
  Vec3 A, B, C;
};

std::vector<Triangle> Triangles(const csg::Mesh& mesh)
{
  std::vector<Triangle> triangles;
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const int64_t* v = mesh.FacetVertices.data() + mesh.FacetOffsets[f];
    const int64_t n = mesh.FacetOffsets[f + 1] - mesh.FacetOffsets[f];
    for (int64_t k = 1; k + 1 < n; ++k)
    {
      triangles.push_back({ Vec3(&mesh.Points[3 * v[0]]), Vec3(&mesh.Points[3 * v[k]]),
        Vec3(&mesh.Points[3 * v[k + 1]]) });
    }
  }
  return triangles;
}

/** Closest point of a triangle (Ericson, Real-Time Collision Detection, 5.1.5). */
Vec3 ClosestPoint(const Vec3& p, const Triangle& t)
{
  const Vec3 ab = t.B - t.A, ac = t.C - t.A, ap = p - t.A;
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return t.A;
  }
  const Vec3 bp = p - t.B;
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return t.B;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    return t.A + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = p - t.C;
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return t.C;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    return t.A + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
  {
    return t.B + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (t.C - t.B);
  }
  const double denominator = 1 / (va + vb + vc);
  return t.A + (vb * denominator) * ab + (vc * denominator) * ac;
}

/** Distance to a triangle soup: triangles binned into a uniform grid by their bounds, cells
 * searched in growing shells until the best distance is within the searched radius. */
class TriangleGrid
{
public:
  explicit TriangleGrid(const csg::Mesh& mesh)
    : Soup(Triangles(mesh))
  {
    for (const Triangle& t : this->Soup)
    {
      this->Bounds.Add(t.A);
      this->Bounds.Add(t.B);
      this->Bounds.Add(t.C);
    }
    const Vec3 extent = this->Bounds.hi - this->Bounds.lo;
    // About two triangles per cell of a surface that fills the box's shell.
    const double area = 2 * (extent.x * extent.y + extent.y * extent.z + extent.z * extent.x);
    this->Cell = std::max(
      std::sqrt(2 * area / std::max<size_t>(this->Soup.size(), 1)), 1e-6 * csg::Norm(extent));
    for (int a = 0; a < 3; ++a)
    {
      this->Dims[a] = std::clamp(static_cast<int>(extent[a] / this->Cell) + 1, 1, 512);
    }
    // Count, scan, fill.
    std::vector<int64_t> counts(this->NumberOfCells() + 1, 0);
    this->ForEachCell([&](int64_t cell, size_t) { ++counts[cell + 1]; });
    for (size_t i = 1; i < counts.size(); ++i)
    {
      counts[i] += counts[i - 1];
    }
    this->Offsets = counts;
    this->Ids.resize(counts.back());
    this->ForEachCell([&](int64_t cell, size_t t) { this->Ids[counts[cell]++] = t; });
  }

  double Distance(const Vec3& p) const
  {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a)
    {
      c[a] = this->CellIndex(p[a], a);
    }
    double best = std::numeric_limits<double>::infinity();
    const int maximum = *std::max_element(this->Dims.begin(), this->Dims.end());
    for (int r = 0; r <= maximum; ++r)
    {
      // The shell of cells at Chebyshev distance r from c.
      for (int i = c[0] - r; i <= c[0] + r; ++i)
      {
        for (int j = c[1] - r; j <= c[1] + r; ++j)
        {
          const bool face = i == c[0] - r || i == c[0] + r || j == c[1] - r || j == c[1] + r;
          for (int k = c[2] - r; k <= c[2] + r; k += face ? 1 : std::max(2 * r, 1))
          {
            if (i < 0 || j < 0 || k < 0 || i >= this->Dims[0] || j >= this->Dims[1] ||
              k >= this->Dims[2])
            {
              continue;
            }
            const int64_t cell = (int64_t(k) * this->Dims[1] + j) * this->Dims[0] + i;
            for (int64_t n = this->Offsets[cell]; n < this->Offsets[cell + 1]; ++n)
            {
              best = std::min(best, Norm(p - ClosestPoint(p, this->Soup[this->Ids[n]])));
            }
          }
        }
      }
      // Unsearched triangles lie in cells more than r away: at least r cells from p.
      if (best <= r * this->Cell)
      {
        break;
      }
    }
    return best;
  }

private:
  int64_t NumberOfCells() const { return int64_t(this->Dims[0]) * this->Dims[1] * this->Dims[2]; }
  int CellIndex(double x, int a) const
  {
    return std::clamp(
      static_cast<int>((x - this->Bounds.lo[a]) / this->Cell), 0, this->Dims[a] - 1);
  }
  template <class Visit>
  void ForEachCell(Visit&& visit) const
  {
    for (size_t t = 0; t < this->Soup.size(); ++t)
    {
      const Triangle& s = this->Soup[t];
      std::array<int, 3> lo, hi;
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = this->CellIndex(std::min({ s.A[a], s.B[a], s.C[a] }), a);
        hi[a] = this->CellIndex(std::max({ s.A[a], s.B[a], s.C[a] }), a);
      }
      for (int k = lo[2]; k <= hi[2]; ++k)
      {
        for (int j = lo[1]; j <= hi[1]; ++j)
        {
          for (int i = lo[0]; i <= hi[0]; ++i)
          {
            visit((int64_t(k) * this->Dims[1] + j) * this->Dims[0] + i, t);
          }
        }
      }
    }
  }

  std::vector<Triangle> Soup;
  csg::Box Bounds;
  double Cell = 1;
  std::array<int, 3> Dims{ { 1, 1, 1 } };
  std::vector<int64_t> Offsets;
  std::vector<size_t> Ids;
};

/** `count` points on the surface, uniform by area. */
std::vector<Vec3> Samples(const csg::Mesh& mesh, int count)
{
  const std::vector<Triangle> triangles = Triangles(mesh);
  std::vector<double> cumulative(triangles.size());
  double total = 0;
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    total += 0.5 * Norm(Cross(triangles[t].B - triangles[t].A, triangles[t].C - triangles[t].A));
    cumulative[t] = total;
  }
  std::mt19937_64 random(1);
  std::vector<Vec3> points;
  for (int i = 0; i < count && total > 0; ++i)
  {
    const size_t t = std::min<size_t>(
      std::lower_bound(cumulative.begin(), cumulative.end(), csgtest::Uniform(random) * total) -
        cumulative.begin(),
      triangles.size() - 1);
    double u = csgtest::Uniform(random), v = csgtest::Uniform(random);
    if (u + v > 1)
    {
      u = 1 - u;
      v = 1 - v;
    }
    const Triangle& s = triangles[t];
    points.push_back(s.A + u * (s.B - s.A) + v * (s.C - s.A));
  }
  return points;
}

struct Accuracy
{
  double Hausdorff = 0; // symmetric, over the samples of both surfaces
  double Mean = 0;      // mean of the two one-sided mean distances
  double VolumeRatio = 0;
};

constexpr int SampleCount = 20000;

Accuracy Measure(const csg::Mesh& surface, const csg::Mesh& truth, const TriangleGrid& truthGrid,
  const std::vector<Vec3>& truthSamples)
{
  Accuracy accuracy;
  const TriangleGrid grid(surface);
  double forward = 0, backward = 0;
  const std::vector<Vec3> samples = Samples(surface, SampleCount);
  for (const Vec3& p : samples)
  {
    const double d = truthGrid.Distance(p);
    accuracy.Hausdorff = std::max(accuracy.Hausdorff, d);
    forward += d;
  }
  for (const Vec3& p : truthSamples)
  {
    const double d = grid.Distance(p);
    accuracy.Hausdorff = std::max(accuracy.Hausdorff, d);
    backward += d;
  }
  accuracy.Mean = 0.5 *
    (forward / std::max<size_t>(samples.size(), 1) +
      backward / std::max<size_t>(truthSamples.size(), 1));
  accuracy.VolumeRatio = csg::MeshVolume(surface) / csg::MeshVolume(truth);
  return accuracy;
}

std::vector<int> ParseList(const std::string& text)
{
  std::vector<int> values;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');)
  {
    values.push_back(std::atoi(item.c_str()));
  }
  return values;
}
}

int main(int argc, char* argv[])
{
  int size = 512, threads = 0;
  std::vector<int> viewCounts{ 8, 16, 32, 42, 68 }, resolutions{ 64, 128, 256, 512 };
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string option = argv[i];
    if (option == "--size")
    {
      size = std::atoi(argv[i + 1]);
    }
    else if (option == "--threads")
    {
      threads = std::atoi(argv[i + 1]);
    }
    else if (option == "--views")
    {
      viewCounts = ParseList(argv[i + 1]);
    }
    else if (option == "--voxels")
    {
      resolutions = ParseList(argv[i + 1]);
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size PX] [--threads N] [--views 8,16,...] "
        "[--voxels 64,128,...]\n",
        argv[0]);
      return 2;
    }
  }

  // The rope: a trefoil tube, seen from cameras at 3 bounding-sphere radii that fit it in
  // 90% of the image (as `vtkcsg views` places them).
  const csg::Mesh rope = csg::MakeTorusKnot(2, 3, 1.0, 0.4, 0.15, 720, 24);
  csg::Box bounds;
  for (int64_t i = 0; i < rope.GetNumberOfPoints(); ++i)
  {
    bounds.Add(Vec3(&rope.Points[3 * i]));
  }
  const Vec3 centre = 0.5 * (bounds.lo + bounds.hi), pad = 0.05 * (bounds.hi - bounds.lo);
  const double radius = 0.5 * Norm(bounds.hi - bounds.lo), distance = 3 * radius;
  const double focal = 0.45 * size * std::sqrt(distance * distance - radius * radius) / radius;
  const int maximumViews = *std::max_element(viewCounts.begin(), viewCounts.end());
  const auto cameras = csg::MakeSphereCameras(maximumViews, centre, distance, focal, size, size);
  std::vector<cv::Mat> masks(cameras.size());
  std::vector<csg::Silhouette> silhouettes(cameras.size());
  double silhouetteSeconds = 0;
  for (size_t i = 0; i < cameras.size(); ++i)
  {
    std::string error;
    if (!csg::RasterizeMask(rope, cameras[i], masks[i], &error))
    {
      std::fprintf(stderr, "view %zu: %s\n", i, error.c_str());
      return 1;
    }
    const double start = Now();
    if (!csg::ExtractSilhouette(masks[i], csg::SilhouetteOptions(), silhouettes[i], &error))
    {
      std::fprintf(stderr, "view %zu: %s\n", i, error.c_str());
      return 1;
    }
    silhouetteSeconds += Now() - start;
  }
  const TriangleGrid truthGrid(rope);
  const std::vector<Vec3> truthSamples = Samples(rope, SampleCount);
  const double pixel = distance / focal; // world size of a pixel at the rope's centre
  std::printf("rope: trefoil tube, %lld triangles, %dx%d views, a pixel is %.5f at the centre; "
              "contours (tolerance 1 px) %.2f ms a view\n",
    (long long)rope.GetNumberOfFacets(), size, size, pixel,
    1e3 * silhouetteSeconds / cameras.size());

  for (int n : viewCounts)
  {
    const std::vector<csg::Camera> someCameras(cameras.begin(), cameras.begin() + n);
    const std::vector<csg::Silhouette> someSilhouettes(
      silhouettes.begin(), silhouettes.begin() + n);
    const std::vector<cv::Mat> someMasks(masks.begin(), masks.begin() + n);

    csg::VisualHullOptions options;
    options.UseBoundingBox = true;
    for (int a = 0; a < 3; ++a)
    {
      options.BoxMin[a] = bounds.lo[a] - pad[a];
      options.BoxMax[a] = bounds.hi[a] + pad[a];
    }
    options.Boolean.NumberOfThreads = threads;
    const csg::VisualHullResult hull =
      csg::ComputeVisualHull(someCameras, someSilhouettes, options);
    if (!hull.Ok)
    {
      std::fprintf(stderr, "N=%d: %s\n", n, hull.ErrorMessage.c_str());
      return 1;
    }
    const auto& s = hull.Statistics;
    const double hullSeconds = s.ConeSeconds + s.BooleanSeconds;
    const Accuracy hullAccuracy = Measure(hull.Hull, rope, truthGrid, truthSamples);
    std::printf("\nN=%2d polyhedral: %8.3f s (cones %.3f, boolean %.3f: topology %.3f, "
                "kd+vertices %.3f, facets %.3f; %d threads, %lld errors), %lld cone facets -> "
                "%lld triangles, Hausdorff %.4f (%.2f px), mean %.5f, volume ratio %.4f\n",
      n, hullSeconds, s.ConeSeconds, s.BooleanSeconds, s.Boolean.TopologySeconds,
      s.Boolean.KdVerticesSeconds, s.Boolean.FacetsSeconds, s.Boolean.Threads,
      (long long)s.Boolean.Errors, (long long)s.ConeFacets,
      (long long)hull.Hull.GetNumberOfFacets(), hullAccuracy.Hausdorff,
      hullAccuracy.Hausdorff / pixel, hullAccuracy.Mean, hullAccuracy.VolumeRatio);

    bool matched = false;
    for (int resolution : resolutions)
    {
      csg::VoxelCarvingOptions carving;
      std::copy(options.BoxMin, options.BoxMin + 3, carving.BoxMin);
      std::copy(options.BoxMax, options.BoxMax + 3, carving.BoxMax);
      const Vec3 extent = Vec3(carving.BoxMax) - Vec3(carving.BoxMin);
      carving.VoxelSize = std::max({ extent.x, extent.y, extent.z }) / resolution;
      carving.NumberOfThreads = threads;
      const csg::VoxelCarvingResult voxels =
        csg::ComputeVoxelCarving(someCameras, someMasks, carving);
      if (!voxels.Ok)
      {
        std::fprintf(stderr, "N=%d, %d voxels: %s\n", n, resolution, voxels.ErrorMessage.c_str());
        return 1;
      }
      const auto& v = voxels.Statistics;
      const double seconds = v.CarveSeconds + v.MeshSeconds;
      const Accuracy accuracy = Measure(voxels.Surface, rope, truthGrid, truthSamples);
      const bool match = !matched && accuracy.Hausdorff <= 1.05 * hullAccuracy.Hausdorff &&
        std::abs(accuracy.VolumeRatio - 1) <= std::abs(hullAccuracy.VolumeRatio - 1);
      std::printf("     voxels %4d: %8.3f s (carve %.3f, mesh %.3f), %lld active voxels, %.1f MB, "
                  "%lld triangles, Hausdorff %.4f, mean %.5f, volume ratio %.4f%s\n",
        resolution, seconds, v.CarveSeconds, v.MeshSeconds, (long long)v.ActiveVoxels,
        v.GridBytes / 1e6, (long long)voxels.Surface.GetNumberOfFacets(), accuracy.Hausdorff,
        accuracy.Mean, accuracy.VolumeRatio, match ? "  <- matched" : "");
      if (match)
      {
        matched = true;
        std::printf("     matched accuracy: voxel / polyhedral time %.2f, triangles %.2f\n",
          seconds / hullSeconds,
          double(voxels.Surface.GetNumberOfFacets()) / hull.Hull.GetNumberOfFacets());
      }
    }
    if (!matched)
    {
      std::printf("     matched accuracy: not reached by the finest grid\n");
    }
  }
  return 0;
}
