// SPDX-License-Identifier: BSD-3-Clause
#include "csgVoxelCarving.h"

#include <opencv2/imgproc.hpp>
#include <openvdb/openvdb.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <array>
#include <chrono>
#include <memory>
#include <optional>

namespace csg
{
namespace
{
using Leaf = openvdb::FloatTree::LeafNodeType;
constexpr int BlockSize = Leaf::DIM; // one OpenVDB leaf per block: 8^3 voxels

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/** One view's silhouette as a signed distance field in world units (approximate). */
class ViewDistance
{
public:
  ViewDistance(const Camera& camera, const cv::Mat& mask)
    : View(camera)
    , FocalInverse(2 / (camera.K[0] + camera.K[4]))
  {
    // Outline midway between pixel centres: half a pixel less than centre-to-centre distance.
    const cv::Mat object = mask != 0, background = mask == 0;
    cv::Mat inside, outside;
    cv::distanceTransform(object, inside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    cv::distanceTransform(background, outside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    this->Pixels.create(mask.size(), CV_32F);
    for (int row = 0; row < mask.rows; ++row)
    {
      for (int column = 0; column < mask.cols; ++column)
      {
        this->Pixels.at<float>(row, column) = object.at<uint8_t>(row, column)
          ? 0.5f - inside.at<float>(row, column)
          : outside.at<float>(row, column) - 0.5f;
      }
    }
  }

  /** Signed distance of x to the viewing cone, negative inside. Beyond the image border the
   * distance to it is added, as nothing is known to be there. */
  double operator()(const Vec3& x) const
  {
    const Vec3 c = this->View.ToCamera(x);
    if (!(c.z > 0))
    {
      return std::numeric_limits<double>::infinity();
    }
    const auto& k = this->View.K;
    const double u = (k[0] * c.x + k[1] * c.y) / c.z + k[2], v = k[4] * c.y / c.z + k[5];
    const double cu = std::clamp(u, 0.0, this->Pixels.cols - 1.0);
    const double cv = std::clamp(v, 0.0, this->Pixels.rows - 1.0);
    const int i = std::min(static_cast<int>(cu), this->Pixels.cols - 2);
    const int j = std::min(static_cast<int>(cv), this->Pixels.rows - 2);
    const double a = cu - i, b = cv - j;
    const float* top = this->Pixels.ptr<float>(j);
    const float* bottom = this->Pixels.ptr<float>(j + 1);
    double value =
      (1 - b) * ((1 - a) * top[i] + a * top[i + 1]) + b * ((1 - a) * bottom[i] + a * bottom[i + 1]);
    const double beyond = std::hypot(u - cu, v - cv);
    if (beyond > 0)
    {
      value = std::max(value, 0.0) + beyond;
    }
    return value * c.z * this->FocalInverse;
  }

private:
  const Camera& View;
  double FocalInverse;
  cv::Mat Pixels; // CV_32F signed distance in pixels, negative inside
};

/** Largest distance over the views, stopping as soon as one exceeds `stop`. */
double CarvedDistance(const std::vector<ViewDistance>& views, const Vec3& x, double stop)
{
  double value = -std::numeric_limits<double>::infinity();
  for (const ViewDistance& view : views)
  {
    value = std::max(value, view(x));
    if (value > stop)
    {
      break;
    }
  }
  return value;
}
}

VoxelCarvingResult ComputeVoxelCarving(const std::vector<Camera>& cameras,
  const std::vector<cv::Mat>& masks, const VoxelCarvingOptions& options)
{
  VoxelCarvingResult result;
  const double h = options.VoxelSize;
  const Vec3 boxMin(options.BoxMin), boxMax(options.BoxMax);
  if (!(h > 0) || !(boxMin.x < boxMax.x && boxMin.y < boxMax.y && boxMin.z < boxMax.z))
  {
    result.ErrorMessage = "voxel carving needs a positive voxel size and a non-empty box";
    return result;
  }
  if (cameras.size() != masks.size() || cameras.empty())
  {
    result.ErrorMessage =
      std::to_string(cameras.size()) + " cameras for " + std::to_string(masks.size()) + " masks";
    return result;
  }
  for (size_t i = 0; i < masks.size(); ++i)
  {
    if (masks[i].type() != CV_8UC1 || masks[i].cols < 2 || masks[i].rows < 2)
    {
      result.ErrorMessage = "mask " + std::to_string(i) + " is not an 8-bit single-channel image";
      return result;
    }
  }
  std::optional<tbb::global_control> threads;
  if (options.NumberOfThreads > 0)
  {
    threads.emplace(tbb::global_control::max_allowed_parallelism, options.NumberOfThreads);
  }

  // PASS 1: the views' distance fields.
  const auto start = std::chrono::steady_clock::now();
  std::vector<ViewDistance> views;
  views.reserve(cameras.size());
  for (size_t i = 0; i < cameras.size(); ++i)
  {
    views.emplace_back(cameras[i], masks[i]);
  }

  // PASS 2: blocks near the surface, voxel by voxel. A block's voxels are within `reach` of
  // its centre; the distance estimate is only roughly 1-Lipschitz (depth scaling, bilinear
  // sampling), hence the factor 1.5 before a block is decided whole.
  std::array<int, 3> voxels, blocks;
  for (int a = 0; a < 3; ++a)
  {
    voxels[a] = static_cast<int>(std::ceil((boxMax[a] - boxMin[a]) / h)) + 1;
    blocks[a] = (voxels[a] + BlockSize - 1) / BlockSize;
  }
  const int64_t numberOfBlocks = int64_t(blocks[0]) * blocks[1] * blocks[2];
  const double band = options.BandVoxels * h;
  const double reach = std::sqrt(3.0) * 0.5 * (BlockSize - 1) * h;
  const double margin = 1.5 * reach + band;
  std::vector<std::unique_ptr<std::array<float, Leaf::SIZE>>> carved(numberOfBlocks);
  const auto voxelCenter = [&](int i, int j, int k) { return boxMin + h * Vec3(i, j, k); };
  tbb::parallel_for(
    tbb::blocked_range<int64_t>(0, numberOfBlocks), [&](const tbb::blocked_range<int64_t>& range) {
      for (int64_t b = range.begin(); b < range.end(); ++b)
      {
        const int bi = BlockSize * static_cast<int>(b % blocks[0]);
        const int bj = BlockSize * static_cast<int>(b / blocks[0] % blocks[1]);
        const int bk = BlockSize * static_cast<int>(b / (int64_t(blocks[0]) * blocks[1]));
        const double half = 0.5 * (BlockSize - 1);
        const double centre =
          CarvedDistance(views, boxMin + h * Vec3(bi + half, bj + half, bk + half), margin);
        if (std::abs(centre) > margin)
        {
          continue; // wholly outside, or wholly inside and filled by the flood fill
        }
        auto values = std::make_unique<std::array<float, Leaf::SIZE>>();
        for (int i = 0; i < BlockSize; ++i)
        {
          for (int j = 0; j < BlockSize; ++j)
          {
            for (int k = 0; k < BlockSize; ++k)
            {
              const double d = CarvedDistance(views, voxelCenter(bi + i, bj + j, bk + k), band);
              (*values)[Leaf::coordToOffset(openvdb::Coord(i, j, k))] =
                static_cast<float>(std::clamp(d, -band, band));
            }
          }
        }
        carved[b] = std::move(values);
      }
    });

  auto grid = openvdb::FloatGrid::create(static_cast<float>(band));
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  auto transform = openvdb::math::Transform::createLinearTransform(h);
  transform->postTranslate(openvdb::Vec3d(boxMin.x, boxMin.y, boxMin.z));
  grid->setTransform(transform);
  openvdb::FloatTree& tree = grid->tree();
  for (int64_t b = 0; b < numberOfBlocks; ++b)
  {
    if (!carved[b])
    {
      continue;
    }
    const openvdb::Coord origin(BlockSize * static_cast<int>(b % blocks[0]),
      BlockSize * static_cast<int>(b / blocks[0] % blocks[1]),
      BlockSize * static_cast<int>(b / (int64_t(blocks[0]) * blocks[1])));
    Leaf* leaf = tree.touchLeaf(origin);
    for (openvdb::Index n = 0; n < Leaf::SIZE; ++n)
    {
      const float value = (*carved[b])[n];
      leaf->setValueOnly(n, value);
      leaf->setActiveState(n, std::abs(value) < band);
    }
    ++result.Statistics.CarvedBlocks;
  }
  result.Statistics.Blocks = numberOfBlocks;
  result.Statistics.CarveSeconds = SecondsSince(start);

  // PASS 3: signs into the decided regions, then the zero level as polygons.
  const auto meshStart = std::chrono::steady_clock::now();
  openvdb::tools::signedFloodFill(tree);
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*grid, points, triangles, quads, 0.0, 0.0);
  Mesh& surface = result.Surface;
  surface.Points.reserve(3 * points.size());
  for (const openvdb::Vec3s& p : points)
  {
    surface.AddPoint(p[0], p[1], p[2]);
  }
  // volumeToMesh winds its polygons clockwise seen from outside (negative values inside):
  // reversed here, as csg::Mesh is counter-clockwise.
  for (const openvdb::Vec3I& t : triangles)
  {
    surface.AddFacet({ t[2], t[1], t[0] });
  }
  for (const openvdb::Vec4I& q : quads)
  {
    surface.AddFacet({ q[2], q[1], q[0] });
    surface.AddFacet({ q[3], q[2], q[0] });
  }
  result.Statistics.MeshSeconds = SecondsSince(meshStart);
  result.Statistics.ActiveVoxels = static_cast<int64_t>(grid->activeVoxelCount());
  result.Statistics.GridBytes = static_cast<int64_t>(grid->memUsage());
  result.Ok = true;
  return result;
}
}
