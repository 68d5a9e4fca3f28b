// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgVoxelCarving_h
#define csgVoxelCarving_h

#include "csgCamera.h"
#include "csgMesh.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
struct VoxelCarvingOptions
{
  double BoxMin[3] = { 0, 0, 0 }, BoxMax[3] = { 0, 0, 0 }; // the carved region
  double VoxelSize = 0;
  double BandVoxels = 3;   // half width of the narrow band stored around the surface
  int NumberOfThreads = 0; // 0: all hardware threads
};

struct VoxelCarvingStatistics
{
  int64_t Blocks = 0;       // 8^3 voxel blocks of the box
  int64_t CarvedBlocks = 0; // blocks near the surface, evaluated voxel by voxel
  int64_t ActiveVoxels = 0; // narrow-band voxels in the grid
  int64_t GridBytes = 0;    // the sparse grid's memory
  double CarveSeconds = 0;  // distance transforms and voxel values
  double MeshSeconds = 0;   // sign flood fill and volumeToMesh
};

struct VoxelCarvingResult
{
  bool Ok = false;
  std::string ErrorMessage;
  Mesh Surface; // triangles, outward
  VoxelCarvingStatistics Statistics;
};

/**
 * The baseline the polyhedral hull is compared with: voxel carving on a sparse OpenVDB grid,
 * meshed by openvdb::tools::volumeToMesh at the zero level.
 *
 * Each voxel stores the intersection (maximum) over views of the silhouette's signed distance
 * (negative inside), measured in pixels by distance transforms of masks[i] (CV_8U, non-zero =
 * object, bilinear between pixel centres, the outline midway between object and background
 * centres) and scaled to world units by depth / focal length. The zero level then falls
 * between voxels instead of on their faces, so the mesh is not a staircase. Only blocks of
 * 8^3 voxels whose centre lies within a block's reach of the surface are evaluated voxel by
 * voxel; the others are decided whole and left to the sign flood fill (work and memory grow
 * with the surface area, not the volume). False with a message for an empty box, a
 * non-positive voxel size, or masks that do not match the cameras.
 */
VoxelCarvingResult ComputeVoxelCarving(const std::vector<Camera>& cameras,
  const std::vector<cv::Mat>& masks, const VoxelCarvingOptions& options);
}

#endif
