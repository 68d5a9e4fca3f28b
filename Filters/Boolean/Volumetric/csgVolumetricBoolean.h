// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgVolumetricBoolean_h
#define csgVolumetricBoolean_h

#include "csgBooleanFunction.h"
#include "csgMesh.h"
#include "csgNaryBoolean.h"

#include <vector>

namespace csg
{
struct VolumetricOptions
{
  /** The voxel's edge in world units; 0: the joint box's diagonal over AutomaticVoxels. */
  double VoxelSize = 0;
  int NumberOfThreads = 0; // 0: all hardware threads
  /** Called on the caller's thread with a fraction in [0, 1]; false aborts. */
  std::function<bool(double)> Progress;
};

/** Voxels along the joint box's diagonal when the voxel size is automatic. */
constexpr double AutomaticVoxels = 256;

/**
 * The boolean function `f` of the inputs on level sets (OpenVDB), for inputs the exact kernel
 * refuses: each input becomes a narrow-band signed distance field (meshToVolume, whose sign
 * comes from a flood fill from outside, so overlapping or self-intersecting shells are their
 * union, and a hole up to about two voxels across is closed: the fill does not get through
 * the voxels the surface crosses; an input left with no voxel inside is an error, not an
 * empty solid); at each voxel the result's distance is
 * signed by f of the inputs' signs and sized by the nearest surface of an input whose flip
 * changes f there (so xor and at-least-k work as union and intersection do); volumeToMesh
 * meshes its zero crossing. Open meshes and meshes with stray points are taken; the result
 * is self-checked (closed, oriented) like the exact kernel's. Each output polygon's
 * InputIndex is the input whose surface is nearest; InputCellId is -1. The statistics carry
 * the voxel size and an error estimate: half a voxel's diagonal.
 */
NaryBooleanResult ComputeVolumetricBoolean(
  const std::vector<Mesh>& inputs, const BooleanFunction& f, const VolumetricOptions& options);
}

#endif
