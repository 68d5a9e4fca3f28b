// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgInputShells_h
#define csgInputShells_h

#include "csgMesh.h"
#include "csgTopologyPass.h"

#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
/**
 * The positive winding rule on each input's shells (after the topology pass).
 *
 * The kernel makes vertices only where different inputs meet, so the surface of an input
 * must bound its positive-winding region as it is: no two of its facets may cross, and each
 * shell (facets connected across edges) must separate winding 0 in front of it from winding
 * 1 behind it. A shell nested in another of the same orientation, or an inside-out shell in
 * the open, bounds nothing by that rule: it is left out of the input. Shells that cross are
 * refused, since their crossings would need vertices of one input.
 */
struct InputShells
{
  std::string Error;              // a crossing, or an input left with nothing
  std::vector<uint8_t> KeptFacet; // per facet of the topology
  int64_t Dropped = 0;            // shells bounding nothing, left out
  int64_t SnapCrossings = 0;      // facet pairs crossing on the grid only, not before the snap
  /** Per input, 1 where shells of it cross each other (none crosses itself): the kernel then
   * takes each of its shells as an input of its own, their windings added (csgShellSplit). */
  std::vector<uint8_t> CrossingShells;
  std::vector<int32_t> ShellOf;  // with crossing shells: per facet, the lowest facet of its shell
  std::vector<int8_t> ShellSign; // ... and per shell (at that facet) the sign of its volume
};

/**
 * Finds the first pair of facets of one shell of an input whose interiors cross (along a
 * segment), the inputs whose shells cross each other, and the shells that bound nothing. Facets
 * sharing an edge, and facets that only touch, are no crossing. A pair that crosses on the grid but
 * not on the input's own coordinates
 * (`inputs`, the meshes the topology was built from) is the snap's doing, not the input's:
 * two of its sheets within a grid step of each other. It is counted, not refused; the
 * winding may then be off by one within that step of them. Inputs flagged in `unsearched`
 * (NaryBooleanOptions::RoundedResults) are not searched. A shell whose winding from the
 * others differs from corner to corner touches another and is kept.
 */
InputShells ClassifyShells(const Topology& topology, const std::vector<Mesh>& inputs,
  const std::vector<uint8_t>& unsearched);

/**
 * The inputs again with only the kept facets (the topology's, already split where not
 * planar and convex), in snapped input coordinates; `cells` gives, per input, each facet's
 * cell in the original input.
 */
std::vector<Mesh> KeptInputs(
  const Topology& topology, const InputShells& shells, std::vector<std::vector<int64_t>>& cells);
}

#endif
