// SPDX-License-Identifier: BSD-3-Clause
// Triangulation of planar loops (TriangulateWinding, exact predicates): a face with many holes
// comes out locally Delaunay (no fans of slivers from its corners), covers its loops exactly,
// keeps loop edges once; the pieces of one face merge into one region again; loops that would
// need a new point are refused.
#include "csgExactTriangulation.h"
#include "csgFacetRegions.h"
#include "csgTestCheck.h"
#include "csgTestTopology.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace
{
constexpr double Pi = 3.14159265358979323846;

struct Loops
{
  std::vector<csg::Vec3> Points;
  std::vector<int32_t> Offsets{ 0 }, Ids;

  void Add(const std::vector<csg::Vec3>& loop)
  {
    for (const csg::Vec3& p : loop)
    {
      Ids.push_back(static_cast<int32_t>(Points.size()));
      Points.push_back(p);
    }
    Offsets.push_back(static_cast<int32_t>(Ids.size()));
  }
  double Area() const
  {
    double area = 0;
    for (size_t l = 0; l + 1 < Offsets.size(); ++l)
    {
      for (int32_t k = Offsets[l]; k < Offsets[l + 1]; ++k)
      {
        const csg::Vec3 &a = Points[Ids[k]],
                        &b = Points[Ids[k + 1 < Offsets[l + 1] ? k + 1 : Offsets[l]]];
        area += 0.5 * (a.x * b.y - a.y * b.x);
      }
    }
    return area;
  }
};

/** A 100 x 100 square with a grid of clockwise 12-gon holes, corners off the grid lines. */
Loops PlateWithHoles(int side)
{
  Loops loops;
  loops.Add({ { 0, 0, 0 }, { 100, 0, 0 }, { 100, 100, 0 }, { 0, 100, 0 } });
  const double pitch = 90.0 / side;
  for (int k = 0; k < side * (side - 1); ++k) // the last row missing: a wide empty strip
  {
    std::vector<csg::Vec3> hole;
    for (int j = 12; j > 0; --j)
    {
      const double a = 2 * Pi * j / 12;
      hole.emplace_back(5 + pitch * (k % side + 0.5) + 0.3 * pitch * std::cos(a),
        5 + pitch * (k / side + 0.5) + 0.3 * pitch * std::sin(a), 0);
    }
    loops.Add(hole);
  }
  return loops;
}

struct Shape
{
  double Covered = 0;        // area of the triangles
  int Reversed = 0;          // triangles of the wrong orientation
  int NotDelaunay = 0;       // interior edges whose opposite angles sum to more than pi
  bool LoopEdgesOnce = true; // every loop edge in one triangle, every other edge in two
};

Shape Examine(const Loops& loops, const std::vector<int32_t>& triangles)
{
  Shape shape;
  std::map<std::pair<int32_t, int32_t>, int32_t> opposite; // directed edge -> opposite corner
  for (size_t t = 0; t < triangles.size(); t += 3)
  {
    const csg::Vec3 &a = loops.Points[triangles[t]], &b = loops.Points[triangles[t + 1]],
                    &c = loops.Points[triangles[t + 2]];
    const double area = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    shape.Covered += area;
    shape.Reversed += area <= 0;
    for (int k = 0; k < 3; ++k)
    {
      opposite[{ triangles[t + k], triangles[t + (k + 1) % 3] }] = triangles[t + (k + 2) % 3];
    }
  }
  auto angle = [&](int32_t at, int32_t p, int32_t q) {
    const csg::Vec3 u = loops.Points[p] - loops.Points[at], v = loops.Points[q] - loops.Points[at];
    return std::atan2(csg::Norm(csg::Cross(u, v)), csg::Dot(u, v));
  };
  size_t unpaired = 0;
  for (const auto& [edge, c] : opposite)
  {
    const auto back = opposite.find({ edge.second, edge.first });
    if (back == opposite.end())
    {
      ++unpaired;
    }
    else if (edge.first < edge.second &&
      angle(c, edge.first, edge.second) + angle(back->second, edge.first, edge.second) > Pi + 1e-6)
    {
      ++shape.NotDelaunay;
    }
  }
  for (size_t l = 0; l + 1 < loops.Offsets.size(); ++l)
  {
    for (int32_t k = loops.Offsets[l]; k < loops.Offsets[l + 1]; ++k)
    {
      const int32_t next = k + 1 < loops.Offsets[l + 1] ? k + 1 : loops.Offsets[l];
      shape.LoopEdgesOnce &= opposite.count({ loops.Ids[k], loops.Ids[next] }) == 1 &&
        !opposite.count({ loops.Ids[next], loops.Ids[k] });
    }
  }
  shape.LoopEdgesOnce &= unpaired == loops.Ids.size();
  return shape;
}
}

int main()
{
  const csg::Vec3 up(0, 0, 1);

  // One loop: ear clipping would fan out from one corner of a long polygon.
  {
    Loops loops;
    std::vector<csg::Vec3> comb{ { 0, 0, 0 }, { 50, 0, 0 } };
    for (int k = 20; k >= 0; --k)
    {
      comb.emplace_back(2.5 * k, 1 + 0.2 * (k % 2), 0);
    }
    loops.Add(comb);
    std::vector<int32_t> triangles;
    CSG_CHECK(csg::TriangulateWinding(
                loops.Offsets, loops.Ids, loops.Points.data(), up, false, false, triangles),
      "comb triangulated");
    const Shape shape = Examine(loops, triangles);
    CSG_CHECK(shape.Reversed == 0 && shape.LoopEdgesOnce && shape.NotDelaunay == 0,
      "comb: %d reversed, %d not Delaunay", shape.Reversed, shape.NotDelaunay);
  }

  // Regions: a unit cube whose top face is a fan of slivers from one corner to points along
  // its far edges (labelled by face) merges back into one Delaunay region; the mesh stays
  // closed with the same volume and each facet keeps its face's label.
  {
    csg::Mesh cube;
    for (int k = 0; k < 8; ++k)
    {
      cube.AddPoint(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    }
    std::vector<int64_t> alongX, alongY; // on edge 5-7 (x = 1) and edge 6-7 (y = 1), from 5 and 6
    for (int k = 1; k < 10; ++k)
    {
      alongX.push_back(cube.AddPoint(1, 0.1 * k, 1));
      alongY.push_back(cube.AddPoint(0.1 * k, 1, 1));
    }
    std::vector<int64_t> labels;
    auto facet = [&](const std::vector<int64_t>& ids, int64_t label) {
      cube.AddFacet(ids.begin(), ids.end());
      labels.push_back(label);
    };
    facet({ 0, 4, 6, 2 }, 0);
    std::vector<int64_t> right{ 1, 3, 7 };
    right.insert(right.end(), alongX.rbegin(), alongX.rend());
    right.push_back(5);
    facet(right, 1);
    facet({ 0, 1, 5, 4 }, 2);
    std::vector<int64_t> far{ 2, 6 };
    far.insert(far.end(), alongY.begin(), alongY.end());
    far.insert(far.end(), { 7, 3 });
    facet(far, 3);
    facet({ 0, 2, 3, 1 }, 4);
    std::vector<int64_t> rim{ 5 };
    rim.insert(rim.end(), alongX.begin(), alongX.end());
    rim.push_back(7);
    rim.insert(rim.end(), alongY.rbegin(), alongY.rend());
    rim.push_back(6);
    for (size_t k = 0; k + 1 < rim.size(); ++k)
    {
      facet({ 4, rim[k], rim[k + 1] }, 5);
    }
    auto smallestTopAngle = [&](const std::vector<int64_t>& labelOf) {
      double smallest = Pi;
      for (int64_t f = 0; f < cube.GetNumberOfFacets(); ++f)
      {
        for (int k = 0; labelOf[f] == 5 && k < 3; ++k)
        {
          const int64_t* ids = &cube.FacetVertices[cube.FacetOffsets[f]];
          const csg::Vec3 a(&cube.Points[3 * ids[k]]), b(&cube.Points[3 * ids[(k + 1) % 3]]),
            c(&cube.Points[3 * ids[(k + 2) % 3]]);
          smallest = std::min(
            smallest, std::atan2(csg::Norm(csg::Cross(b - a, c - a)), csg::Dot(b - a, c - a)));
        }
      }
      return smallest;
    };
    const csgtest::TopologyReport before =
      csgtest::CheckTopology(cube.Points, cube.FacetOffsets, cube.FacetVertices);
    CSG_CHECK(before.IsClosedManifold() && std::fabs(csg::MeshVolume(cube) - 1) < 1e-12,
      "fanned cube is closed with volume %.12g", csg::MeshVolume(cube));
    const double fan = smallestTopAngle(labels);

    const std::vector<int64_t> from = csg::RetessellateRegions(cube, labels);
    std::vector<int64_t> labelOf;
    for (int64_t f : from)
    {
      labelOf.push_back(labels[f]);
    }
    const csgtest::TopologyReport after =
      csgtest::CheckTopology(cube.Points, cube.FacetOffsets, cube.FacetVertices);
    CSG_CHECK(after.IsClosedManifold() && std::fabs(csg::MeshVolume(cube) - 1) < 1e-12,
      "merged cube is closed with volume %.12g", csg::MeshVolume(cube));
    int top = 0;
    bool labelled = static_cast<int64_t>(from.size()) == cube.GetNumberOfFacets();
    for (int64_t f = 0; labelled && f < cube.GetNumberOfFacets(); ++f)
    {
      bool onTop = true;
      for (int64_t k = cube.FacetOffsets[f]; k < cube.FacetOffsets[f + 1]; ++k)
      {
        onTop &= cube.Points[3 * cube.FacetVertices[k] + 2] == 1;
      }
      top += onTop;
      labelled &= onTop == (labelOf[f] == 5);
    }
    CSG_CHECK(
      top == 20 && labelled, "top: %d triangles, labels %s", top, labelled ? "kept" : "lost");
    const double merged = smallestTopAngle(labelOf);
    // Points along straight edges bound what any tessellation of them reaches (5.1 degrees).
    CSG_CHECK(merged > 1.5 * fan, "smallest angle on top: fan %.1f, merged %.1f degrees",
      fan * 180 / Pi, merged * 180 / Pi);
  }
  // The exact kernel's triangulation: a constrained Delaunay triangulation with exact predicates,
  // the region by winding number. The plate: covered, its loops' edges once, Delaunay.
  {
    const Loops loops = PlateWithHoles(8);
    std::vector<int32_t> triangles;
    CSG_CHECK(csg::TriangulateWinding(
                loops.Offsets, loops.Ids, loops.Points.data(), up, false, false, triangles),
      "plate with holes triangulated by winding");
    const Shape shape = Examine(loops, triangles);
    CSG_CHECK(std::fabs(shape.Covered - loops.Area()) <= 1e-9 * loops.Area() &&
        shape.Reversed == 0 && shape.LoopEdgesOnce && shape.NotDelaunay == 0,
      "by winding: covered %.12g of %.12g, %d reversed, %d not Delaunay", shape.Covered,
      loops.Area(), shape.Reversed, shape.NotDelaunay);
  }
  // Sheets of both orientations meeting at common points: a counter-clockwise square [0, 2]^2
  // and a clockwise one [1, 3] x [0, 2] wind +1 over [0, 1], 0 over [1, 2], -1 over [2, 3].
  {
    Loops sheets;
    sheets.Add({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 2, 2, 0 }, { 1, 2, 0 }, { 0, 2, 0 } });
    sheets.Add({ { 1, 0, 0 }, { 1, 2, 0 }, { 2, 2, 0 }, { 3, 2, 0 }, { 3, 0, 0 }, { 2, 0, 0 } });
    // One point a position: the second loop's corners are the first's where they meet.
    for (int32_t& id : sheets.Ids)
    {
      for (int32_t k = 0; k < 6; ++k)
      {
        if (id >= 6 && sheets.Points[id].x == sheets.Points[k].x &&
          sheets.Points[id].y == sheets.Points[k].y)
        {
          id = k;
        }
      }
    }
    for (bool negative : { false, true })
    {
      std::vector<int32_t> triangles;
      const bool ok = csg::TriangulateWinding(
        sheets.Offsets, sheets.Ids, sheets.Points.data(), up, true, negative, triangles);
      double area = 0, lo = 3, hi = 0;
      for (size_t k = 0; k < triangles.size(); k += 3)
      {
        const csg::Vec3 &a = sheets.Points[triangles[k]], &b = sheets.Points[triangles[k + 1]],
                        &c = sheets.Points[triangles[k + 2]];
        area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
        lo = std::min({ lo, a.x, b.x, c.x });
        hi = std::max({ hi, a.x, b.x, c.x });
      }
      CSG_CHECK(
        ok && std::fabs(area - 2) < 1e-12 && lo == (negative ? 2 : 0) && hi == (negative ? 3 : 1),
        "%s sheet: area %g over x in [%g, %g]", negative ? "negative" : "positive", area, lo, hi);
    }
  }
  // Loops whose rounded positions are all on one line (a flat fin, as the sheets' boundary
  // can leave; the triangulation has no faces then) are refused: the exact points decide.
  {
    Loops flat;
    flat.Add({ { 0, 0, 0 }, { 1, 1, 0 }, { 3, 3, 0 } });
    flat.Add({ { 5, 5, 0 }, { 4, 4, 0 } });
    for (bool negative : { false, true })
    {
      std::vector<int32_t> triangles;
      CSG_CHECK(!csg::TriangulateWinding(
                  flat.Offsets, flat.Ids, flat.Points.data(), up, true, negative, triangles),
        "loops on one line refused");
    }
  }
  // Refused, for the exact points to settle: loops that cross away from their points, two ids
  // at one position, a corner inside another loop's edge.
  {
    const struct
    {
      const char* Name;
      std::vector<std::vector<csg::Vec3>> Loops;
    } refused[] = {
      { "bow tie", { { { 0, 0, 0 }, { 2, 2, 0 }, { 2, 0, 0 }, { 0, 2, 0 } } } },
      { "a hole poking 1e-13 through the outer loop",
        { { { 0, 0, 0 }, { 10, 0, 0 }, { 10, 10, 0 }, { 0, 10, 0 } },
          { { 2, 2, 0 }, { 5, 10 + 1e-13, 0 }, { 8, 2, 0 }, { 5, 1, 0 } } } },
      { "squares sharing a corner",
        { { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } },
          { { 1, 1, 0 }, { 2, 1, 0 }, { 2, 2, 0 }, { 1, 2, 0 } } } },
      { "corner on an edge",
        { { { 0, 0, 0 }, { 4, 0, 0 }, { 4, 4, 0 }, { 0, 4, 0 } },
          { { 0, 2, 0 }, { 1, 2.5, 0 }, { 1, 1.5, 0 } } } },
    };
    for (const auto& c : refused)
    {
      Loops loops;
      for (const auto& loop : c.Loops)
      {
        loops.Add(loop);
      }
      std::vector<int32_t> triangles;
      CSG_CHECK(!csg::TriangulateWinding(
                  loops.Offsets, loops.Ids, loops.Points.data(), up, false, false, triangles),
        "%s refused", c.Name);
    }
  }
  return csgtest::Finish("TestTessellation");
}
