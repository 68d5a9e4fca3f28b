// SPDX-License-Identifier: BSD-3-Clause
#include "csgShellSplit.h"

#include <algorithm>
#include <map>
#include <string>
#include <unordered_map>

namespace csg
{
namespace
{
/** f of the original inputs, each the positive winding rule over its shells. */
class ShellFunction final : public BooleanFunction
{
public:
  struct Group
  {
    std::vector<int32_t> Members; // inputs of the split
    int Inverted = 0;             // how many of them are inside-out shells turned outward
  };

  ShellFunction(const BooleanFunction& f, std::vector<Group> groups, std::vector<uint8_t> flipped)
    : F(f.ToString())
    , Groups(std::move(groups))
    , Flipped(std::move(flipped))
  {
    this->NumberOfInputs = static_cast<int>(this->Flipped.size());
    this->Original =
      BooleanFunction::Parse(this->F, static_cast<int>(this->Groups.size()), nullptr);
  }

  bool Evaluate(const IndicatorVector& shells) const override
  {
    IndicatorVector inputs(static_cast<int>(this->Groups.size()));
    for (size_t m = 0; m < this->Groups.size(); ++m)
    {
      int inside = 0;
      for (int32_t s : this->Groups[m].Members)
      {
        inside += shells.Get(s) != (this->Flipped[s] != 0);
      }
      inputs.Set(static_cast<int>(m), inside > this->Groups[m].Inverted);
    }
    return this->Original->Evaluate(inputs);
  }

  Ternary EvaluateTernary(const TernaryVector& shells) const override
  {
    TernaryVector inputs(static_cast<int>(this->Groups.size()));
    for (size_t m = 0; m < this->Groups.size(); ++m)
    {
      int inside = 0, unknown = 0;
      for (int32_t s : this->Groups[m].Members)
      {
        if (!shells.Known.Get(s))
        {
          ++unknown;
        }
        else
        {
          inside += shells.Value.Get(s) != (this->Flipped[s] != 0);
        }
      }
      const int threshold = this->Groups[m].Inverted + 1;
      if (inside >= threshold || inside + unknown < threshold)
      {
        inputs.Known.Set(static_cast<int>(m), true);
        inputs.Value.Set(static_cast<int>(m), inside >= threshold);
      }
    }
    return this->Original->EvaluateTernary(inputs);
  }

  std::string ToString() const override { return this->F; }

private:
  std::string F; // of the original inputs
  std::unique_ptr<BooleanFunction> Original;
  std::vector<Group> Groups;
  std::vector<uint8_t> Flipped;
};
}

ShellSplit SplitCrossingShells(const Topology& t, const InputShells& shells,
  const BooleanFunction& f, const std::vector<uint8_t>& rounded)
{
  ShellSplit split;
  std::vector<ShellFunction::Group> groups(t.NumberOfMeshes);
  std::vector<std::unordered_map<int32_t, int64_t>> pointIds; // per input of the split
  for (int m = 0; m < t.NumberOfMeshes; ++m)
  {
    const bool whole = !shells.CrossingShells[m];
    // The input's shells in the order of their lowest facet, each a new input.
    std::map<int32_t, int32_t> inputOf;
    for (int32_t facet = t.MeshFacetBegin[m]; facet < t.MeshFacetBegin[m + 1]; ++facet)
    {
      const int32_t shell = whole ? t.MeshFacetBegin[m] : shells.ShellOf[facet];
      if (!whole && shells.ShellSign[shell] == 0)
      {
        continue; // no volume: winding 0 on both sides
      }
      auto found = inputOf.find(shell);
      if (found == inputOf.end())
      {
        found = inputOf.emplace(shell, static_cast<int32_t>(split.Inputs.size())).first;
        split.Inputs.emplace_back();
        split.Cells.emplace_back();
        pointIds.emplace_back();
        split.Original.push_back(m);
        split.Flipped.push_back(!whole && shells.ShellSign[shell] < 0);
        split.Rounded.push_back(m < static_cast<int>(rounded.size()) ? rounded[m] : 0);
        groups[m].Members.push_back(found->second);
        groups[m].Inverted += split.Flipped.back();
      }
      const int32_t input = found->second;
      Mesh& mesh = split.Inputs[input];
      const size_t first = mesh.FacetVertices.size();
      for (int32_t s = t.Begin(facet); s < t.End(facet); ++s)
      {
        const int32_t p = t.FacetPoints[s];
        const auto added = pointIds[input].emplace(p, mesh.GetNumberOfPoints());
        if (added.second)
        {
          const Vec3& x = t.OriginalPoints[p];
          mesh.AddPoint(x.x, x.y, x.z);
        }
        mesh.FacetVertices.push_back(added.first->second);
      }
      if (split.Flipped[input])
      {
        std::reverse(mesh.FacetVertices.begin() + static_cast<std::ptrdiff_t>(first),
          mesh.FacetVertices.end());
      }
      mesh.FacetOffsets.push_back(static_cast<int64_t>(mesh.FacetVertices.size()));
      split.Cells[input].push_back(t.FacetInputCell[facet]);
    }
    if (groups[m].Members.empty())
    {
      split.Inputs.clear();
      return split;
    }
  }
  split.Function = std::make_unique<ShellFunction>(f, std::move(groups), split.Flipped);
  return split;
}
}
