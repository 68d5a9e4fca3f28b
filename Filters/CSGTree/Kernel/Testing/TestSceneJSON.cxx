// SPDX-License-Identifier: BSD-3-Clause
// .csg.json files: exact round trips of random scenes (every type, transforms, colours),
// n-ary operations folded left, one error per kind of malformed file naming the JSON
// pointer, and million-node files (deep chains, one wide n-ary node) read without recursion.
#include "csgRandomScene.h"
#include "csgSceneJSON.h"
#include "csgTestCheck.h"

#include <chrono>
#include <cstring>

using csg::NodeType;
using csg::Scene;
using csg::Vec3;

namespace
{
bool SamePrimitive(const csg::Primitive& a, const csg::Primitive& b)
{
  return a.Type == b.Type && std::memcmp(&a.A, &b.A, sizeof(Vec3)) == 0 &&
    std::memcmp(&a.B, &b.B, sizeof(Vec3)) == 0 && a.R0 == b.R0 && a.R1 == b.R1 &&
    a.HasTransform == b.HasTransform &&
    std::memcmp(a.Transform, b.Transform, sizeof(a.Transform)) == 0 &&
    std::memcmp(a.Inverse, b.Inverse, sizeof(a.Inverse)) == 0 && a.HasColor == b.HasColor &&
    std::memcmp(a.Color, b.Color, sizeof(a.Color)) == 0;
}

void TestRoundTrip(std::mt19937_64& rng)
{
  for (int trial = 0; trial < 60; ++trial)
  {
    Scene s = csgtest::RandomScene(rng, 1 + trial, static_cast<csgtest::TreeShape>(trial % 3), 0.1);
    for (csg::Primitive& p : s.Primitives)
    {
      p.HasColor = csgtest::Uniform(rng, 0, 1) < 0.3;
      if (p.HasColor)
      {
        for (double& c : p.Color)
        {
          c = csgtest::Uniform(rng, 0, 1);
        }
      }
    }
    const std::string text = csg::WriteSceneJSON(s);
    Scene back;
    std::string error;
    CSG_CHECK(csg::ReadSceneJSON(text, back, &error), "%s", error.c_str());
    bool same = back.Primitives.size() == s.Primitives.size() &&
      back.Nodes.size() == s.Nodes.size() && back.Root == s.Root && back.Parents == s.Parents;
    for (size_t i = 0; same && i < s.Primitives.size(); ++i)
    {
      same = SamePrimitive(s.Primitives[i], back.Primitives[i]);
    }
    for (size_t i = 0; same && i < s.Nodes.size(); ++i)
    {
      const csg::Node &a = s.Nodes[i], &b = back.Nodes[i];
      same =
        a.Type == b.Type && a.Left == b.Left && a.Right == b.Right && a.Primitive == b.Primitive;
    }
    CSG_CHECK(same && csg::WriteSceneJSON(back) == text, "trial %d does not round trip", trial);
  }
}

void TestFoldLeft()
{
  // (box - sphere0) - sphere1 as one n-ary difference; a 3-way union on top.
  const char* text = R"({"format": "vtkcsg-scene", "version": 1,
    "primitives": [{"type": "box", "min": [-2, -1, -1], "max": [2, 1, 1]},
                   {"type": "sphere", "center": [-1, 0, 0], "radius": 0.5},
                   {"type": "sphere", "center": [1, 0, 0], "radius": 0.5, "color": [1, 0, 0]},
                   {"type": "cylinder", "p0": [5, 0, 0], "p1": [6, 0, 0], "radius": 0.5,
                    "transform": [1, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1, 0, 0, 0, 0, 1]}],
    "nodes": [{"prim": 0}, {"prim": 1}, {"prim": 2},
              {"op": "difference", "children": [0, 1, 2]}, {"prim": 3}, {"prim": 1},
              {"op": "union", "children": [3, 4, 5]}],
    "root": 6})";
  Scene s;
  std::string error;
  CSG_CHECK(csg::ReadSceneJSON(text, s, &error), "%s", error.c_str());
  CSG_CHECK(s.Nodes.size() == 9 && s.Nodes[3].Type == NodeType::Difference &&
      s.Nodes[3].Right == 2 && s.Nodes[s.Nodes[3].Left].Left == 0 &&
      s.Nodes[s.Nodes[3].Left].Right == 1,
    "difference [0, 1, 2] is not (0 - 1) - 2");
  // Node 5 puts sphere 1 back into the union.
  CSG_CHECK(s.Contains(s.Root, Vec3(0, 0, 0)) && !s.Contains(3, Vec3(-1, 0, 0)) &&
      s.Contains(s.Root, Vec3(-1, 0, 0)) && !s.Contains(s.Root, Vec3(1.2, 0, 0)) &&
      s.Contains(s.Root, Vec3(5.5, 2, 0)) && !s.Contains(s.Root, Vec3(5.5, 0, 0)),
    "n-ary membership");
  CSG_CHECK(s.Primitives[2].HasColor && s.Primitives[2].Color[0] == 1 &&
      s.Primitives[2].Color[1] == 0 && s.Primitives[2].Color[3] == 1,
    "colour");
}

/** The valid scene above with one edit: text replaced by another. */
std::string Edit(const std::string& from, const std::string& to)
{
  std::string text = R"({"format": "vtkcsg-scene", "version": 1,
"primitives": [{"type": "sphere", "center": [0, 0, 0], "radius": 1},
 {"type": "torus", "center": [0, 0, 0], "axis": [0, 0, 1], "major": 2, "minor": 0.5}],
"nodes": [{"prim": 0}, {"prim": 1}, {"op": "union", "children": [0, 1]}],
"root": 2})";
  const size_t at = text.find(from);
  CSG_CHECK(at != std::string::npos, "'%s' not in the template", from.c_str());
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

void TestErrors()
{
  const auto expect = [](const std::string& text, const char* message) {
    Scene s;
    std::string error;
    const bool ok = csg::ReadSceneJSON(text, s, &error);
    CSG_CHECK(!ok && error.find(message) != std::string::npos, "expected \"%s\", got \"%s\"",
      message, error.c_str());
  };
  Scene good;
  CSG_CHECK(csg::ReadSceneJSON(Edit("", ""), good, nullptr), "template does not load");

  expect(Edit("\"root\": 2}", "\"root\": 2"), "invalid JSON: [json.exception.parse_error");
  expect("[1, 2]", "/: expected an object, got array");
  expect(Edit("\"format\": \"vtkcsg-scene\", ", ""), "/: missing field \"format\"");
  expect(Edit("vtkcsg-scene", "obj"), "/format: expected \"vtkcsg-scene\"");
  expect(Edit("\"version\": 1", "\"version\": 2"), "/version: unsupported version 2");
  expect(Edit("\"primitives\": [", "\"primitives\": 5, \"unused\": ["),
    "/primitives: expected an array, got number");
  expect(
    Edit("\"nodes\": [{\"prim\": 0}, {\"prim\": 1}, {\"op\": \"union\", \"children\": [0, 1]}]",
      "\"nodes\": 3"),
    "/nodes: expected an array, got number");
  expect(Edit(", \"radius\": 1", ""), "/primitives/0: missing field \"radius\"");
  expect(Edit("\"radius\": 1", "\"radius\": \"1\""),
    "/primitives/0/radius: expected a number, got string");
  expect(Edit("\"radius\": 1", "\"radius\": -1"), "/primitives/0/radius: must be a positive");
  expect(Edit("\"radius\": 1", "\"radius\": 1e999"), "number overflow parsing '1e999'");
  expect(Edit("[0, 0, 0], \"radius\"", "[0, 0], \"radius\""),
    "/primitives/0/center: expected an array of 3 numbers");
  expect(Edit("[0, 0, 0], \"radius\"", "[0, null, 0], \"radius\""),
    "/primitives/0/center/1: expected a number, got null");
  expect(Edit("\"type\": \"sphere\"", "\"type\": \"blob\""),
    "/primitives/0/type: unknown primitive type \"blob\"");
  expect(Edit("\"type\": \"sphere\"", "\"type\": 3"),
    "/primitives/0/type: expected a string, got number");
  expect(
    Edit("\"minor\": 0.5", "\"minor\": 2"), "/primitives/1/minor: must satisfy 0 < minor < major");
  expect(Edit("\"axis\": [0, 0, 1]", "\"axis\": [0, 0, 0]"),
    "/primitives/1/axis: must be a finite non-zero");
  expect(Edit("\"radius\": 1", "\"radius\": 1, \"transform\": [1, 0, 0]"),
    "/primitives/0/transform: expected an array of 16");
  expect(
    Edit("\"radius\": 1", "\"radius\": 1, \"transform\": [1,0,0,0, 0,0,0,0, 0,0,1,0, 0,0,0,1]"),
    "/primitives/0/transform: not an invertible affine matrix");
  expect(Edit("\"radius\": 1", "\"radius\": 1, \"color\": [1, 2, 0]"),
    "/primitives/0/color/1: colour components");
  expect(
    Edit("{\"prim\": 1}", "{\"prim\": 1, \"op\": \"union\"}"), "/nodes/1: expected exactly one of");
  expect(Edit("{\"prim\": 1}", "{}"), "/nodes/1: expected exactly one of");
  expect(Edit("{\"prim\": 1}", "{\"prim\": 2}"),
    "/nodes/1/prim: primitive 2 out of range (2 primitives)");
  expect(Edit("{\"prim\": 1}", "{\"prim\": 0.5}"),
    "/nodes/1/prim: expected an integer primitive id, got number");
  expect(Edit("\"union\", \"children\": [0, 1]", "\"xor\", \"children\": [0, 1]"),
    "/nodes/2/op: unknown operation \"xor\"");
  expect(Edit("\"children\": [0, 1]", "\"children\": [0]"),
    "/nodes/2/children: an operation needs at least 2 children");
  expect(Edit("\"children\": [0, 1]", "\"children\": [0, 7]"),
    "/nodes/2/children/1: node 7 out of range (3 nodes)");
  expect(Edit("\"children\": [0, 1]", "\"children\": [0, \"1\"]"),
    "/nodes/2/children/1: expected an integer node id, got string");
  expect(Edit("\"children\": [0, 1]", "\"children\": [0, 0]"),
    "/nodes/2/children/1: node 0 is already a child of node 2");
  // The issue's own sketch, {"op": ..., "children": [1, 0]} at index 1: a self-cycle.
  expect(Edit("{\"prim\": 1}, {\"op\": \"union\", \"children\": [0, 1]}]",
           "{\"op\": \"difference\", \"children\": [1, 0]}, {\"prim\": 1}]"),
    "/nodes: node 1 is on a cycle");
  expect(Edit("\"root\": 2", "\"root\": 0"), "/root: node 0 is a child of node 2");
  expect(Edit("\"root\": 2", "\"root\": 3"), "/root: node 3 out of range (3 nodes)");
  expect(Edit(",\n\"root\": 2", ""), "/: missing field \"root\"");
  std::string error;
  Scene s;
  CSG_CHECK(!csg::ReadSceneJSONFile("/nonexistent/x.csg.json", s, &error) &&
      error == "/nonexistent/x.csg.json: cannot open",
    "%s", error.c_str());
}

/** A million nodes: a left-deep chain as written, and one n-ary union folded on load. */
void TestLargeFiles()
{
  const int n = 500000;
  Scene chain;
  int32_t tree = chain.AddLeaf(chain.AddPrimitive(csg::MakeSphere(Vec3(0, 0, 0), 0.4)));
  for (int i = 1; i < n; ++i)
  {
    tree = chain.AddOperation(NodeType::Union, tree,
      chain.AddLeaf(chain.AddPrimitive(csg::MakeSphere(Vec3(i, 0, 0), 0.4))));
  }
  chain.Root = tree;
  chain.Finalize();
  auto start = std::chrono::steady_clock::now();
  const std::string text = csg::WriteSceneJSON(chain);
  Scene back;
  std::string error;
  CSG_CHECK(csg::ReadSceneJSON(text, back, &error), "%s", error.c_str());
  CSG_CHECK(back.Nodes.size() == chain.Nodes.size() && back.Height() == n - 1 &&
      back.Contains(back.Root, Vec3(n - 1, 0.3, 0)),
    "deep chain");
  std::printf("deep chain, %zu nodes, %.1f MB: write + read %.2f s\n", chain.Nodes.size(),
    text.size() / 1e6,
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());

  start = std::chrono::steady_clock::now();
  std::string wide = "{\"format\": \"vtkcsg-scene\", \"version\": 1, \"primitives\": "
                     "[{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1}], \"nodes\": [";
  for (int i = 0; i < n; ++i)
  {
    wide += "{\"prim\": 0},";
  }
  wide += "{\"op\": \"union\", \"children\": [";
  for (int i = 0; i < n; ++i)
  {
    wide += std::to_string(i) + (i + 1 < n ? "," : "");
  }
  wide += "]}], \"root\": " + std::to_string(n) + "}";
  CSG_CHECK(csg::ReadSceneJSON(wide, back, &error), "%s", error.c_str());
  CSG_CHECK(back.Nodes.size() == 2 * static_cast<size_t>(n) - 1 && back.Height() == n - 1,
    "wide union: %zu nodes, height %d", back.Nodes.size(), back.Height());
  std::printf("%d-child union: read %.2f s\n", n,
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}
}

int main()
{
  std::mt19937_64 rng(3);
  TestRoundTrip(rng);
  TestFoldLeft();
  TestErrors();
  TestLargeFiles();
  return csgtest::Finish("TestSceneJSON");
}
