// SPDX-License-Identifier: BSD-3-Clause
#include "csgPointMembership.h"

#include "csgProgress.h"
#include "csgTopologyPass.h"

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace csg
{
namespace
{
// Blocks of at most this many points run their pruned program point by point: enough to
// pay for the split and the pruning, few enough for a box that prunes well.
constexpr size_t BlockPoints = 128;
// A program this short (one test, perhaps complemented) runs on every point without a split.
constexpr size_t DirectProgram = 2;

enum class Op : uint8_t
{
  Test, // push the membership of Primitive
  Union,
  Intersection,
  Difference,
  Complement
};

struct Instruction
{
  Op Code;
  int32_t Primitive;
};

/** The tree (or a pruned part of it) in postfix; empty when constant, with Value its value. */
struct Program
{
  std::vector<Instruction> Code;
  bool Value = false;
};

bool Convex(PrimitiveType type)
{
  return type != PrimitiveType::Torus;
}

/**
 * Rewrites `from` for the points of `box`: tests of primitives whose bounds miss the box
 * become false, of convex primitives holding its eight corners true, and constants fold
 * through the operations.
 */
class Pruner
{
public:
  Pruner(const Scene& scene, const std::vector<Box>& bounds)
    : Scene_(scene)
    , Bounds(bounds)
  {
  }

  void Prune(const Program& from, const Box& box, Program& to)
  {
    to.Code.clear();
    this->Stack.clear();
    for (const Instruction& in : from.Code)
    {
      if (in.Code == Op::Test)
      {
        const Value v = this->TestValue(in.Primitive, box);
        this->Stack.push_back({ v, to.Code.size() });
        if (v == Value::Open)
        {
          to.Code.push_back(in);
        }
        continue;
      }
      if (in.Code == Op::Complement)
      {
        Entry& e = this->Stack.back();
        if (e.V == Value::Open)
        {
          to.Code.push_back(in);
        }
        else
        {
          e.V = e.V == Value::True ? Value::False : Value::True;
        }
        continue;
      }
      const Entry b = this->Stack.back();
      this->Stack.pop_back();
      Entry& a = this->Stack.back();
      // A constant emits nothing, so b's code (if any) starts where a's would.
      const Value result = Combine(in.Code, a.V, b.V);
      if (result == Value::Open && a.V == Value::Open && b.V == Value::Open)
      {
        to.Code.push_back(in);
      }
      else if (result == Value::Open && in.Code == Op::Difference && a.V == Value::True) // 1 - b
      {
        to.Code.push_back({ Op::Complement, -1 });
      }
      else if (result != Value::Open)
      {
        to.Code.resize(a.Start);
      }
      a.V = result;
    }
    to.Value = this->Stack.back().V == Value::True;
    if (this->Stack.back().V != Value::Open)
    {
      to.Code.clear();
    }
  }

private:
  enum class Value : uint8_t
  {
    False,
    True,
    Open
  };
  struct Entry
  {
    Value V;
    size_t Start;
  };
  const Scene& Scene_;
  const std::vector<Box>& Bounds;
  std::vector<Entry> Stack;

  /** The operation on two values, Open where a test remains; with one operand constant, the
   * open one's code is the result's (or its complement's, for 1 - b). */
  static Value Combine(Op op, Value a, Value b)
  {
    const bool open = a == Value::Open || b == Value::Open;
    switch (op)
    {
      case Op::Union:
        return a == Value::True || b == Value::True ? Value::True
          : open                                    ? Value::Open
                                                    : Value::False;
      case Op::Intersection:
        return a == Value::False || b == Value::False ? Value::False
          : open                                      ? Value::Open
                                                      : Value::True;
      default: // difference
        return a == Value::False || b == Value::True ? Value::False
          : open                                     ? Value::Open
                                                     : Value::True;
    }
  }

  Value TestValue(int32_t primitive, const Box& box) const
  {
    if (!this->Bounds[primitive].Overlaps(box))
    {
      return Value::False;
    }
    const Primitive& p = this->Scene_.Primitives[primitive];
    if (!Convex(p.Type))
    {
      return Value::Open;
    }
    for (int corner = 0; corner < 8; ++corner)
    {
      const Vec3 c((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
        (corner & 4) ? box.hi.z : box.lo.z);
      if (!PrimitiveContains(p, c))
      {
        return Value::Open;
      }
    }
    return Value::True;
  }
};

/** The scene's tree under the root in postfix (children left to right, then the node). */
Program Compile(const Scene& scene)
{
  Program program;
  VisitPostOrder(
    scene, scene.Root,
    [&](int32_t node) {
      program.Code.push_back({ Op::Test, scene.Nodes[node].Primitive });
      return true;
    },
    [&](int32_t node) {
      const NodeType type = scene.Nodes[node].Type;
      program.Code.push_back({ type == NodeType::Union ? Op::Union
          : type == NodeType::Intersection             ? Op::Intersection
                                                       : Op::Difference,
        -1 });
      return true;
    });
  return program;
}

bool Evaluate(const Scene& scene, const Program& program, const Vec3& p,
  std::vector<uint8_t>& stack, int64_t& tests)
{
  if (program.Code.empty())
  {
    return program.Value;
  }
  if (program.Code.size() == 1)
  {
    ++tests;
    return PrimitiveContains(scene.Primitives[program.Code[0].Primitive], p);
  }
  stack.clear();
  for (const Instruction& in : program.Code)
  {
    switch (in.Code)
    {
      case Op::Test:
        ++tests;
        stack.push_back(PrimitiveContains(scene.Primitives[in.Primitive], p));
        continue;
      case Op::Complement:
        stack.back() = !stack.back();
        continue;
      default:
        break;
    }
    const bool b = stack.back();
    stack.pop_back();
    const bool a = stack.back();
    stack.back() = in.Code == Op::Union ? a || b : in.Code == Op::Intersection ? a && b : a && !b;
  }
  return stack.back();
}

Box BoundsOf(const std::vector<Vec3>& points, const int32_t* begin, const int32_t* end)
{
  Box box;
  for (const int32_t* i = begin; i != end; ++i)
  {
    box.Add(points[*i]);
  }
  return box;
}

/** The KD split of the points by their median along their box's longest axis, each half
 * with the program pruned to its box, down to blocks; halves in parallel. */
struct Classifier
{
  const Scene& Scene_;
  const std::vector<Vec3>& Points;
  const std::vector<Box>& Bounds;
  std::vector<PointClass>& Classes;
  const std::atomic<bool>& Abort;
  std::atomic<int64_t> Done{ 0 };
  std::atomic<int64_t> Blocks{ 0 };
  std::atomic<int64_t> Tests{ 0 };

  /** The points of [begin, end), one by one, by `program`: a block. */
  void Run(int32_t* begin, int32_t* end, const Program& program)
  {
    thread_local std::vector<uint8_t> stack;
    int64_t tests = 0;
    for (const int32_t* i = begin; i != end; ++i)
    {
      this->Classes[*i] = Evaluate(this->Scene_, program, this->Points[*i], stack, tests)
        ? PointClass::Inside
        : PointClass::Outside;
    }
    this->Tests += tests;
    this->Blocks += 1;
    this->Done += end - begin;
  }

  void Classify(int32_t* begin, int32_t* end, const Box& box, const Program& parent)
  {
    if (this->Abort)
    {
      return;
    }
    Pruner pruner(this->Scene_, this->Bounds);
    Program program;
    pruner.Prune(parent, box, program);
    const size_t count = static_cast<size_t>(end - begin);
    if (program.Code.empty() || count <= BlockPoints)
    {
      this->Run(begin, end, program);
      return;
    }
    if (program.Code.size() <= DirectProgram)
    {
      // Nothing left to prune but the test itself, cheaper than a split.
      tbb::parallel_for(tbb::blocked_range<int32_t*>(begin, end, BlockPoints),
        [&](const tbb::blocked_range<int32_t*>& range) {
          this->Run(range.begin(), range.end(), program);
        });
      return;
    }
    const Vec3 extent = box.hi - box.lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
      : extent.y >= extent.z                                      ? 1
                                                                  : 2;
    int32_t* middle = begin + count / 2;
    std::nth_element(begin, middle, end,
      [&](int32_t a, int32_t b) { return this->Points[a][axis] < this->Points[b][axis]; });
    tbb::task_group halves;
    halves.run(
      [&] { this->Classify(begin, middle, BoundsOf(this->Points, begin, middle), program); });
    this->Classify(middle, end, BoundsOf(this->Points, middle, end), program);
    halves.wait();
  }
};

/** The indices of the points with finite coordinates. */
std::vector<int32_t> FinitePoints(const std::vector<Vec3>& points)
{
  std::vector<int32_t> finite;
  finite.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    const Vec3& p = points[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
    {
      finite.push_back(static_cast<int32_t>(i));
    }
  }
  return finite;
}

void Count(const std::vector<PointClass>& classes, MembershipCounts& counts)
{
  for (PointClass c : classes)
  {
    counts.Inside += c == PointClass::Inside;
    counts.Skipped += c == PointClass::Skipped;
  }
  counts.Outside = static_cast<int64_t>(classes.size()) - counts.Inside - counts.Skipped;
}
}

bool ClassifyPoints(const Scene& scene, const std::vector<Vec3>& points,
  const MembershipOptions& options, std::vector<PointClass>& classes, MembershipCounts& counts)
{
  counts = MembershipCounts();
  classes.assign(points.size(), PointClass::Skipped);
  std::vector<int32_t> finite = FinitePoints(points);
  std::vector<Box> bounds(scene.Primitives.size());
  for (size_t k = 0; k < bounds.size(); ++k)
  {
    bounds[k] = PrimitiveBounds(scene.Primitives[k]);
  }
  const Program program = Compile(scene);
  std::atomic<bool> abort{ false };
  Classifier classifier{ scene, points, bounds, classes, abort };
  const double total = static_cast<double>(std::max<size_t>(1, finite.size()));
  const bool finished = RunWithProgress(
    WorkerThreads(options.NumberOfThreads), options.Progress, abort,
    [&] { return std::min(0.99, classifier.Done.load() / total); },
    [&] {
      int32_t* begin = finite.data();
      int32_t* end = begin + finite.size();
      classifier.Classify(begin, end, BoundsOf(points, begin, end), program);
    });
  if (!finished)
  {
    classes.clear();
    counts = MembershipCounts();
    return false;
  }
  Count(classes, counts);
  counts.Blocks = classifier.Blocks;
  counts.PrimitiveTests = classifier.Tests;
  return true;
}

std::string ClassifyPoints(const Mesh& solid, const std::vector<Vec3>& points,
  const MembershipOptions& options, std::vector<PointClass>& classes, MembershipCounts& counts)
{
  counts = MembershipCounts();
  classes.clear();
  Topology topology;
  const std::string refused = BuildTopology({ solid }, topology);
  if (!refused.empty())
  {
    return refused;
  }
  // The box of the snapped input in world units: a point beyond it is outside (and beyond
  // the grid's range, where it would not snap).
  Box world;
  world.Add(topology.Grid.ToWorld(GridPoint{ { static_cast<int64_t>(topology.Bounds.lo.x),
    static_cast<int64_t>(topology.Bounds.lo.y), static_cast<int64_t>(topology.Bounds.lo.z) } }));
  world.Add(topology.Grid.ToWorld(GridPoint{ { static_cast<int64_t>(topology.Bounds.hi.x),
    static_cast<int64_t>(topology.Bounds.hi.y), static_cast<int64_t>(topology.Bounds.hi.z) } }));
  classes.assign(points.size(), PointClass::Skipped);
  const std::vector<int32_t> finite = FinitePoints(points);
  std::atomic<bool> abort{ false };
  std::atomic<int64_t> done{ 0 };
  const double total = static_cast<double>(std::max<size_t>(1, finite.size()));
  const bool finished = RunWithProgress(
    WorkerThreads(options.NumberOfThreads), options.Progress, abort,
    [&] { return std::min(0.99, done.load() / total); },
    [&] {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, finite.size(), 1024),
        [&](const tbb::blocked_range<size_t>& range) {
          if (abort)
          {
            return;
          }
          for (size_t k = range.begin(); k != range.end(); ++k)
          {
            const int32_t i = finite[k];
            bool inside = false;
            if (world.Contains(points[i]))
            {
              ImplicitPoint probe; // order 0: a grid point that the perturbation leaves put
              probe.P = topology.Grid.Snap(points[i]);
              const Vec3 at(static_cast<double>(probe.P.x[0]), static_cast<double>(probe.P.x[1]),
                static_cast<double>(probe.P.x[2]));
              inside = topology.Winding.Inside(topology, 0, probe, at);
            }
            classes[i] = inside ? PointClass::Inside : PointClass::Outside;
          }
          done += static_cast<int64_t>(range.size());
        });
    });
  if (!finished)
  {
    classes.clear();
    return "aborted";
  }
  Count(classes, counts);
  return std::string();
}
}
