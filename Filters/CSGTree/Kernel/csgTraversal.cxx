// SPDX-License-Identifier: BSD-3-Clause
#include "csgTraversal.h"

#include <cmath>

namespace csg
{
using namespace table;

// clang-format off
const uint16_t CSGTables[3][3][3] = {
  { // union:          Enter R                      Exit R                        Miss R
    /* Enter L */ { RetLIfCloser | RetRIfCloser, RetRIfCloser | LoopL,          RetL },
    /* Exit L  */ { RetLIfCloser | LoopR,        LoopLIfCloser | LoopRIfCloser, RetL },
    /* Miss L  */ { RetR,                        RetR,                          Miss } },
  { // intersection
    /* Enter L */ { LoopLIfCloser | LoopRIfCloser, RetLIfCloser | LoopR,        Miss },
    /* Exit L  */ { RetRIfCloser | LoopL,          RetLIfCloser | RetRIfCloser, Miss },
    /* Miss L  */ { Miss,                          Miss,                        Miss } },
  { // difference
    /* Enter L */ { RetLIfCloser | LoopR,                 LoopLIfCloser | LoopRIfCloser, RetL },
    /* Exit L  */ { RetLIfCloser | RetRIfCloser | FlipR,  RetRIfCloser | FlipR | LoopL,  RetL },
    /* Miss L  */ { Miss,                                 Miss,                          Miss } }
};
// clang-format on

namespace
{
/** The virtual root V: its left sub-tree is the real root, its right one is empty. */
constexpr int32_t VirtualRoot = -1;

/** Ray against a node's bounds over (tMin, +inf); inclusive, so touching counts. */
bool IntersectBox(const Box& box, const Ray& ray, double tMin)
{
  double t0 = tMin, t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
  {
    const double o = ray.Origin[i], d = ray.Direction[i];
    if (d == 0)
    {
      if (o < box.lo[i] || o > box.hi[i])
      {
        return false;
      }
      continue;
    }
    const double tLo = (box.lo[i] - o) / d, tHi = (box.hi[i] - o) / d;
    t0 = std::max(t0, d > 0 ? tLo : tHi);
    t1 = std::min(t1, d > 0 ? tHi : tLo);
  }
  return t0 <= t1;
}

/** INTERSECT of a leaf: its first crossing after tMin, classified. */
Hit IntersectLeaf(const Scene& scene, int32_t leaf, const Ray& ray, double tMin)
{
  const int32_t primitive = scene.Nodes[leaf].Primitive;
  Crossing c;
  bool enter = false;
  Hit hit;
  if (FirstCrossing(scene.Primitives[primitive], ray, tMin, c, enter))
  {
    hit.T = c.T;
    hit.Normal = c.Normal;
    hit.Primitive = primitive;
    hit.Face = c.Face;
    hit.State = enter ? HitState::Enter : HitState::Exit;
  }
  return hit;
}

/** Registers and stacks of one ray's automaton (Fig. 3 and 4). */
struct Automaton
{
  Automaton(const Scene& scene, const Ray& ray, TraversalStacks& stacks, double tMin)
    : S(scene)
    , R(ray)
    , Stacks(stacks)
    , TMin(tMin)
  {
  }

  const Scene& S;
  const Ray& R;
  TraversalStacks& Stacks;
  int32_t Node = VirtualRoot;
  double TMin;
  Hit L, Rgh; // (tL, NL) and (tR, NR)
  TraversalAction Action = TraversalAction::GotoLft;

  int32_t Left(int32_t node) const { return node == VirtualRoot ? S.Root : S.Nodes[node].Left; }
  int32_t Right(int32_t node) const { return S.Nodes[node].Right; }
  bool IsLeaf(int32_t node) const { return S.Nodes[node].Type == NodeType::Primitive; }

  void PushAction(TraversalAction a) { Stacks.Actions.push_back(a); }
  TraversalAction PopAction()
  {
    const TraversalAction a = Stacks.Actions.back();
    Stacks.Actions.pop_back();
    return a;
  }
  void PushPrimitive(const Hit& h) { Stacks.Primitives.push_back(h); }
  Hit PopPrimitive()
  {
    const Hit h = Stacks.Primitives.back();
    Stacks.Primitives.pop_back();
    return h;
  }
  void PushTime(double t) { Stacks.Times.push_back(t); }
  double PopTime()
  {
    const double t = Stacks.Times.back();
    Stacks.Times.pop_back();
    return t;
  }

  /**
   * GOTOPARENT with the sub-tree's result: it lands in the parent's register for the side
   * it came from, and the parent resumes with the action it pushed before descending.
   */
  void Return(const Hit& result)
  {
    const int32_t parent = Node == S.Root ? VirtualRoot : S.Parents[Node];
    (Left(parent) == Node ? L : Rgh) = result;
    Node = parent;
    Action = PopAction();
  }

  /** GoTo (Fig. 4, left): descend into one child; intersect the leaves under it at once. */
  void GoTo()
  {
    Node = Action == TraversalAction::GotoLft ? Left(Node) : Right(Node);
    if (IsLeaf(Node))
    {
      Return(IntersectLeaf(S, Node, R, TMin));
      return;
    }
    const int32_t left = Left(Node), right = Right(Node);
    bool gotoL = IntersectBox(S.Bounds[left], R, TMin);
    bool gotoR = IntersectBox(S.Bounds[right], R, TMin);
    L = Hit();
    Rgh = Hit();
    if (gotoL && IsLeaf(left))
    {
      L = IntersectLeaf(S, left, R, TMin);
      gotoL = false;
    }
    if (gotoR && IsLeaf(right))
    {
      Rgh = IntersectLeaf(S, right, R, TMin);
      gotoR = false;
    }
    if (gotoL && gotoR)
    {
      // Both sides are operations: the right one starts from this node's tmin, which the
      // left one will have moved by its loops.
      PushTime(TMin);
      PushAction(TraversalAction::LoadLft);
      PushAction(TraversalAction::SaveLft);
      Action = TraversalAction::GotoLft;
    }
    else if (gotoL)
    {
      PushPrimitive(Rgh);
      PushAction(TraversalAction::LoadRgh);
      Action = TraversalAction::GotoLft;
    }
    else if (gotoR)
    {
      PushPrimitive(L);
      PushAction(TraversalAction::LoadLft);
      Action = TraversalAction::GotoRgh;
    }
    else
    {
      Action = TraversalAction::Compute;
    }
  }

  /** COMPUTE (Fig. 4, right): apply the CSG table; true once the virtual root has its hit. */
  bool Compute()
  {
    if (Action == TraversalAction::LoadLft)
    {
      L = PopPrimitive();
    }
    else if (Action == TraversalAction::LoadRgh)
    {
      Rgh = PopPrimitive();
    }
    if (Node == VirtualRoot)
    {
      return true; // V = root u (empty): its table row "Miss R" returns L for every state
    }
    const int op = static_cast<int>(S.Nodes[Node].Type) - static_cast<int>(NodeType::Union);
    const uint16_t actions = CSGTables[op][static_cast<int>(L.State)][static_cast<int>(Rgh.State)];
    const bool leftCloser = L.T <= Rgh.T, rightCloser = Rgh.T < L.T;
    if (actions & Miss)
    {
      Return(Hit());
    }
    else if ((actions & RetL) || ((actions & RetLIfCloser) && leftCloser))
    {
      Return(L);
    }
    else if ((actions & RetR) || ((actions & RetRIfCloser) && rightCloser))
    {
      if (actions & FlipR)
      {
        // Leaving the subtracted solid enters the difference, and vice versa.
        Rgh.Normal = -Rgh.Normal;
        Rgh.State = Rgh.State == HitState::Enter ? HitState::Exit : HitState::Enter;
      }
      Return(Rgh);
    }
    else if ((actions & LoopL) || ((actions & LoopLIfCloser) && leftCloser))
    {
      TMin = L.T;
      PushPrimitive(Rgh);
      PushAction(TraversalAction::LoadRgh);
      Action = TraversalAction::GotoLft;
    }
    else if ((actions & LoopR) || ((actions & LoopRIfCloser) && rightCloser))
    {
      TMin = Rgh.T;
      PushPrimitive(L);
      PushAction(TraversalAction::LoadLft);
      Action = TraversalAction::GotoRgh;
    }
    else
    {
      Return(Hit());
    }
    return false;
  }
};
}

TraversalResult Traverse(const Scene& scene, const Ray& ray, double tMin, TraversalStacks& stacks)
{
  stacks.Actions.clear();
  stacks.Primitives.clear();
  stacks.Times.clear();
  Automaton a(scene, ray, stacks, tMin);
  a.PushAction(TraversalAction::Compute); // V's continuation once the root has returned
  TraversalResult result;
  for (;;)
  {
    ++result.Steps;
    if (a.Action == TraversalAction::SaveLft)
    {
      a.TMin = a.PopTime();
      a.PushPrimitive(a.L);
      a.Action = TraversalAction::GotoRgh;
    }
    if (a.Action == TraversalAction::GotoLft || a.Action == TraversalAction::GotoRgh)
    {
      a.GoTo();
    }
    else if (a.Compute())
    {
      break;
    }
  }
  if (std::isfinite(a.L.T))
  {
    result.Nearest = a.L;
  }
  return result;
}
}
