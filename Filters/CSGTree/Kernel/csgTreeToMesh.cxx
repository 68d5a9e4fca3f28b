// SPDX-License-Identifier: BSD-3-Clause
#include "csgTreeToMesh.h"

#include "csgFacetRegions.h"
#include "csgTreeOptimizer.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>

namespace csg
{
namespace
{
/** A mesh with the ray tracer's ids of its facets, and the facet of the primitive's
 * tessellation each lies on. */
struct Solid
{
  Mesh Surface;
  std::vector<int32_t> PrimitiveId, FaceId, SourceFacet;
  std::vector<uint8_t> Flipped;
  bool Rounded = false; // a boolean's result (NaryBooleanOptions::RoundedResults), not a leaf
};

/**
 * The pieces of each primitive facet as one polygon with holes, tessellated again: each
 * boolean only tessellates the pieces of its input facets, so a cascade would otherwise
 * cut the previous steps' slivers into ever thinner ones.
 */
void MergeFacetPieces(Solid& solid)
{
  std::vector<int64_t> labels(solid.PrimitiveId.size());
  for (size_t f = 0; f < labels.size(); ++f)
  {
    labels[f] = (static_cast<int64_t>(solid.PrimitiveId[f]) << 33) |
      (static_cast<int64_t>(static_cast<uint32_t>(solid.SourceFacet[f])) << 1) | solid.Flipped[f];
  }
  const std::vector<int64_t> from = RetessellateRegions(solid.Surface, labels);
  Solid merged;
  for (int64_t f : from)
  {
    merged.PrimitiveId.push_back(solid.PrimitiveId[f]);
    merged.FaceId.push_back(solid.FaceId[f]);
    merged.SourceFacet.push_back(solid.SourceFacet[f]);
    merged.Flipped.push_back(solid.Flipped[f]);
  }
  merged.Surface = std::move(solid.Surface);
  merged.Rounded = solid.Rounded;
  solid = std::move(merged);
}

// Expression tokens: mesh indices are >= 0.
enum Token : int32_t
{
  Open = -1,
  Close = -2,
  Or = -3,
  And = -4,
  Minus = -5
};

/** An expression over meshes 0, 1, ... */
struct Expression
{
  std::vector<int32_t> Tokens{ 0 };
  int Precedence = 3; // of its outermost operator: 1 | and -, 2 &, 3 a mesh
};

/** op(l, r), r's meshes numbered after l's `offset` ones, with parentheses only where the
 * grammar needs them (| and - left-associative, & binding tighter), so that long chains
 * such as an OpenSCAD difference of many holes stay flat. */
Expression Join(NodeType op, const Expression& l, const Expression& r, int32_t offset)
{
  Expression out;
  out.Precedence = op == NodeType::Intersection ? 2 : 1;
  const bool wrapLeft = l.Precedence < out.Precedence, wrapRight = r.Precedence <= out.Precedence;
  out.Tokens.clear();
  if (wrapLeft)
  {
    out.Tokens.push_back(Open);
  }
  out.Tokens.insert(out.Tokens.end(), l.Tokens.begin(), l.Tokens.end());
  if (wrapLeft)
  {
    out.Tokens.push_back(Close);
  }
  out.Tokens.push_back(op == NodeType::Union ? Or : (op == NodeType::Intersection ? And : Minus));
  if (wrapRight)
  {
    out.Tokens.push_back(Open);
  }
  for (int32_t t : r.Tokens)
  {
    out.Tokens.push_back(t >= 0 ? t + offset : t);
  }
  if (wrapRight)
  {
    out.Tokens.push_back(Close);
  }
  return out;
}

/** A subtree not computed yet: its meshes and the expression over them; or nothing at all. */
struct Partial
{
  bool Empty = false;
  std::vector<int32_t> Solids; // indices into the pool
  Expression Function;
};

std::string Text(const std::vector<int32_t>& tokens)
{
  std::string s;
  for (int32_t t : tokens)
  {
    switch (t)
    {
      case Open:
        s += '(';
        break;
      case Close:
        s += ')';
        break;
      case Or:
        s += '|';
        break;
      case And:
        s += '&';
        break;
      case Minus:
        s += '-';
        break;
      default:
        s += std::to_string(t);
    }
  }
  return s;
}

Partial Nothing()
{
  Partial p;
  p.Empty = true;
  return p;
}

class Evaluator
{
public:
  Evaluator(const Scene& scene, const TreeToMeshOptions& options, TreeToMeshResult& result)
    : S(scene)
    , Options(options)
    , Result(result)
  {
    for (const Box& b : scene.Bounds)
    {
      if (std::isfinite(b.lo.x) && std::isfinite(b.hi.x) && std::isfinite(b.lo.y) &&
        std::isfinite(b.hi.y) && std::isfinite(b.lo.z) && std::isfinite(b.hi.z))
      {
        this->FiniteBounds.Add(b);
      }
    }
  }

  Partial Leaf(int32_t node)
  {
    Partial p;
    p.Solids = { this->AddLeaf(node) };
    return p;
  }

  /** op(l, r) as a partial, computed once it holds G meshes or more. */
  bool Combine(NodeType op, Partial l, Partial r, Partial& out)
  {
    if (l.Empty || r.Empty)
    {
      const bool keepsLeft = r.Empty && op != NodeType::Intersection;
      const bool keepsRight = l.Empty && op == NodeType::Union;
      out = keepsLeft ? std::move(l) : (keepsRight ? std::move(r) : Nothing());
      return true;
    }
    out.Function = Join(op, l.Function, r.Function, static_cast<int32_t>(l.Solids.size()));
    out.Solids = std::move(l.Solids);
    out.Solids.insert(out.Solids.end(), r.Solids.begin(), r.Solids.end());
    const int g = this->Options.GroupingFactor;
    return g <= 0 || static_cast<int>(out.Solids.size()) < g || this->Evaluate(out);
  }

  /** Runs the n-ary boolean of a partial, which then holds its one result mesh. */
  bool Evaluate(Partial& p)
  {
    if (p.Empty || p.Solids.size() == 1)
    {
      return true;
    }
    NaryBooleanResult r;
    if (!this->Run(p.Solids, p.Function, r))
    {
      return false;
    }
    if (r.GetNumberOfPolygons() == 0)
    {
      p = Nothing();
      return true;
    }
    Solid solid;
    solid.Rounded = true;
    solid.Surface.Points = r.Points;
    solid.Surface.FacetOffsets = r.PolygonOffsets;
    solid.Surface.FacetVertices = r.PolygonVertices;
    for (int64_t k = 0; k < r.GetNumberOfPolygons(); ++k)
    {
      const Solid& from = this->Pool[p.Solids[r.InputIndex[k]]];
      const int64_t cell = r.InputCellId[k];
      solid.PrimitiveId.push_back(from.PrimitiveId[cell]);
      solid.FaceId.push_back(from.FaceId[cell]);
      solid.SourceFacet.push_back(from.SourceFacet[cell]);
      solid.Flipped.push_back(static_cast<uint8_t>(from.Flipped[cell] ^ r.Flipped[k]));
    }
    MergeFacetPieces(solid);
    for (int32_t s : p.Solids)
    {
      this->Pool[s] = Solid(); // consumed: keep memory to what is still needed
    }
    this->Pool.push_back(std::move(solid));
    p.Solids = { static_cast<int32_t>(this->Pool.size()) - 1 };
    p.Function = Expression();
    return true;
  }

  Solid Take(int32_t solid) { return std::move(this->Pool[solid]); }

  bool RoundedRefused = false; // a boolean refused an input that was a rounded result

private:
  /** The leaf's closed polyhedron, added to the pool. */
  int32_t AddLeaf(int32_t node)
  {
    const int32_t primitive = this->S.Nodes[node].Primitive;
    const std::vector<TessellationOptions>& own = this->Options.PrimitiveTessellation;
    Solid solid;
    solid.Surface = TessellatePrimitive(this->S.Primitives[primitive],
      primitive < static_cast<int32_t>(own.size()) ? own[primitive] : this->Options.Tessellation,
      this->FiniteBounds, solid.FaceId);
    solid.PrimitiveId.assign(solid.FaceId.size(), primitive);
    solid.SourceFacet.resize(solid.FaceId.size());
    std::iota(solid.SourceFacet.begin(), solid.SourceFacet.end(), 0);
    solid.Flipped.assign(solid.FaceId.size(), 0);
    this->Pool.push_back(std::move(solid));
    return static_cast<int32_t>(this->Pool.size()) - 1;
  }

  /** The n-ary boolean of pool solids. A refusal with a rounded input sets RoundedRefused. */
  bool Run(const std::vector<int32_t>& solids, const Expression& function, NaryBooleanResult& r)
  {
    ParseError parseError;
    const auto f =
      BooleanFunction::Parse(Text(function.Tokens), static_cast<int>(solids.size()), &parseError);
    if (!f)
    {
      this->Result.ErrorMessage = "internal expression error: " + parseError.Message;
      return false;
    }
    std::vector<Mesh> inputs;
    inputs.reserve(solids.size());
    NaryBooleanOptions options = this->Options.Boolean;
    options.RoundedResults.clear();
    bool rounded = false;
    for (int32_t s : solids)
    {
      inputs.push_back(this->Pool[s].Surface);
      options.RoundedResults.push_back(this->Pool[s].Rounded);
      rounded = rounded || this->Pool[s].Rounded;
    }
    r = ComputeNaryBoolean(inputs, *f, options);
    ++this->Result.Booleans;
    this->Result.Errors += r.Statistics.Errors;
    this->Result.ErrorMessage = r.ErrorMessage;
    this->RoundedRefused = !r.Ok && rounded && r.ErrorMessage != "aborted";
    return r.Ok;
  }

  const Scene& S;
  const TreeToMeshOptions& Options;
  TreeToMeshResult& Result;
  Box FiniteBounds;
  std::vector<Solid> Pool;
};

/** The tree bottom-up with the options' grouping factor; `roundedRefused` says whether it
 * failed on a rounded intermediate result. */
TreeToMeshResult Cascade(const Scene& scene, const TreeToMeshOptions& options, bool& roundedRefused)
{
  TreeToMeshResult result;
  const auto start = std::chrono::steady_clock::now();
  if (scene.Root < 0 || scene.Bounds.size() != scene.Nodes.size())
  {
    result.ErrorMessage = "the scene has no root or is not finalized";
    return result;
  }
  // An OpenSCAD difference of 1000 holes is a chain 1000 deep: grouped as it stands, each
  // step would cut the chain's whole, growing result once more. Runs of one operation are
  // rebalanced first (the optimizer's positive form, SAH treelets and associativity, without
  // the type-2 transformations that copy subtrees), so that groups hold nearby solids and the
  // large result is cut once. Point membership and primitive ids are unchanged.
  const bool rebalance = options.Rebalance && options.GroupingFactor > 0;
  Scene balanced;
  if (rebalance)
  {
    TreeOptimizerOptions associativeOnly;
    associativeOnly.MaxDuplicatedLeavesPerLeaf = 0;
    balanced = OptimizeTree(scene, associativeOnly);
  }
  const Scene& tree = rebalance ? balanced : scene;
  Evaluator evaluator(tree, options, result);

  // Partial results wait on a stack of their own.
  std::vector<Partial> done;
  const bool evaluated = VisitPostOrder(
    tree, tree.Root,
    [&](int32_t node) {
      done.push_back(evaluator.Leaf(node));
      return true;
    },
    [&](int32_t node) {
      Partial right = std::move(done.back());
      done.pop_back();
      Partial left = std::move(done.back());
      done.pop_back();
      Partial combined;
      if (!evaluator.Combine(tree.Nodes[node].Type, std::move(left), std::move(right), combined))
      {
        return false;
      }
      done.push_back(std::move(combined));
      return true;
    });
  roundedRefused = evaluator.RoundedRefused;
  if (!evaluated)
  {
    return result;
  }
  Partial& root = done.back();
  if (!evaluator.Evaluate(root))
  {
    roundedRefused = evaluator.RoundedRefused;
    return result;
  }
  if (!root.Empty)
  {
    Solid solid = evaluator.Take(root.Solids.front());
    result.Surface = std::move(solid.Surface);
    result.PrimitiveId = std::move(solid.PrimitiveId);
    result.FaceId = std::move(solid.FaceId);
    result.Flipped = std::move(solid.Flipped);
  }
  result.Ok = true;
  result.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}

TreeToMeshResult TreeToMesh(const Scene& scene, const TreeToMeshOptions& options)
{
  const auto start = std::chrono::steady_clock::now();
  bool roundedRefused = false;
  TreeToMeshResult result = Cascade(scene, options, roundedRefused);
  if (result.Ok || !roundedRefused || options.GroupingFactor <= 0)
  {
    return result;
  }
  // Rounded to doubles, an intermediate result may have a fin flat on the next boolean's
  // grid, or cross itself by a rounding unit: the whole tree in one n-ary boolean has no
  // rounding before the end.
  TreeToMeshOptions atOnce = options;
  atOnce.GroupingFactor = 0;
  TreeToMeshResult whole = Cascade(scene, atOnce, roundedRefused);
  whole.Booleans += result.Booleans;
  whole.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  whole.WholeTreeAtOnce = true;
  return whole;
}

TessellationOptions OpenSCADTessellation(const OpenSCADFacets& facets)
{
  TessellationOptions own;
  own.OpenSCADFragments = true;
  own.Fn = facets.Fn;
  own.Fa = facets.Fa;
  own.Fs = facets.Fs;
  return own;
}

std::vector<TessellationOptions> OpenSCADTessellations(const std::vector<OpenSCADFacets>& facets)
{
  std::vector<TessellationOptions> tessellations;
  for (const OpenSCADFacets& f : facets)
  {
    tessellations.push_back(OpenSCADTessellation(f));
  }
  return tessellations;
}
}
