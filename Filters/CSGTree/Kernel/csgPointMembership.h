// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgPointMembership_h
#define csgPointMembership_h

#include "csgMesh.h"
#include "csgScene.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace csg
{
/** Where a point lies with respect to a solid; Skipped: a coordinate is not finite. */
enum class PointClass : uint8_t
{
  Outside = 0,
  Inside = 1,
  Skipped = 2
};

struct MembershipOptions
{
  int NumberOfThreads = 0; // 0: all hardware threads
  /** Called on the caller's thread with a fraction in [0, 1]; false aborts. */
  std::function<bool(double)> Progress;
};

struct MembershipCounts
{
  int64_t Inside = 0, Outside = 0, Skipped = 0;
  int64_t Blocks = 0;         // groups of nearby points, each with the tree pruned to it
  int64_t PrimitiveTests = 0; // primitive memberships evaluated, over all points
};

/**
 * Membership of many points in the solid of a finalized scene's root (open primitives, as
 * Scene::Contains). The points are sorted into blocks of nearby points; for each block the
 * tree is pruned by the block's box as the KD exploration prunes by a cell (a subtree whose
 * node bounds miss the box is empty, a convex primitive holding the box's corners is full)
 * into a short postfix program, which each of the block's points then runs: a point tests
 * only the primitives near it. Returns false when Progress aborted (classes then unset).
 */
bool ClassifyPoints(const Scene& scene, const std::vector<Vec3>& points,
  const MembershipOptions& options, std::vector<PointClass>& classes, MembershipCounts& counts);

/**
 * Membership in a closed mesh by the boolean kernel's exact winding number (positive rule):
 * each point is snapped to the mesh's grid and decided with the mesh perturbed symbolically,
 * so a point on the surface gets one deterministic answer. Returns an empty string, else why
 * the mesh was refused (the boolean's message for an input) or "aborted".
 */
std::string ClassifyPoints(const Mesh& solid, const std::vector<Vec3>& points,
  const MembershipOptions& options, std::vector<PointClass>& classes, MembershipCounts& counts);
}

#endif
