// SPDX-License-Identifier: BSD-3-Clause
#include "csgSumOfProducts.h"

#include <utility>

namespace csg
{
namespace
{
using Products = std::vector<std::vector<int32_t>>;

/** Products with the number of literals in them, kept as they change. */
struct NormalForm
{
  Products Terms;
  int64_t Literals = 0;
};

NormalForm Intersect(const NormalForm& a, const NormalForm& b)
{
  NormalForm out;
  out.Terms.reserve(a.Terms.size() * b.Terms.size());
  for (const auto& pa : a.Terms)
  {
    for (const auto& pb : b.Terms)
    {
      out.Terms.push_back(pa);
      out.Terms.back().insert(out.Terms.back().end(), pb.begin(), pb.end());
      out.Literals += static_cast<int64_t>(pa.size() + pb.size());
    }
  }
  return out;
}

/** a - b, or false once it would hold more than maxLiterals. */
bool Subtract(NormalForm& a, const NormalForm& b, int64_t maxLiterals)
{
  for (const auto& pb : b.Terms)
  {
    const auto products = static_cast<int64_t>(a.Terms.size());
    const auto size = static_cast<int64_t>(pb.size());
    const int64_t literals = size == 1 ? a.Literals + products : size * (a.Literals + products);
    if (literals > maxLiterals)
    {
      return false;
    }
    if (size == 1)
    {
      for (auto& pa : a.Terms)
      {
        pa.push_back(~pb[0]); // the common case (a union of primitives): no growth
      }
    }
    else
    {
      Products grown;
      grown.reserve(a.Terms.size() * pb.size());
      for (const auto& pa : a.Terms)
      {
        for (int32_t literal : pb)
        {
          grown.push_back(pa);
          grown.back().push_back(~literal);
        }
      }
      a.Terms = std::move(grown);
    }
    a.Literals = literals;
  }
  return true;
}
}

SumOfProducts NormalizeToProducts(const Scene& scene, int64_t maxLiterals)
{
  SumOfProducts result;
  if (scene.Root < 0)
  {
    result.Complete = true;
    return result;
  }
  std::vector<NormalForm> done(scene.Nodes.size());
  bool complete = true;
  VisitPostOrder(
    scene, scene.Root,
    [&](int32_t node) {
      done[node] = { { { scene.Nodes[node].Primitive } }, 1 };
      return true;
    },
    [&](int32_t node) {
      const Node& n = scene.Nodes[node];
      NormalForm left = std::move(done[n.Left]), right = std::move(done[n.Right]);
      done[n.Left] = {};
      done[n.Right] = {};
      if (n.Type == NodeType::Union)
      {
        left.Terms.insert(left.Terms.end(), std::make_move_iterator(right.Terms.begin()),
          std::make_move_iterator(right.Terms.end()));
        left.Literals += right.Literals;
        complete = left.Literals <= maxLiterals;
        done[node] = std::move(left);
      }
      else if (n.Type == NodeType::Intersection)
      {
        const auto pa = static_cast<int64_t>(left.Terms.size());
        const auto pb = static_cast<int64_t>(right.Terms.size());
        complete = pb * left.Literals + pa * right.Literals <= maxLiterals;
        if (complete)
        {
          done[node] = Intersect(left, right);
        }
      }
      else
      {
        complete = Subtract(left, right, maxLiterals);
        done[node] = std::move(left);
      }
      return complete;
    });
  result.Complete = complete;
  if (complete)
  {
    result.Products = std::move(done[scene.Root].Terms);
    result.Literals = done[scene.Root].Literals;
  }
  return result;
}
}
