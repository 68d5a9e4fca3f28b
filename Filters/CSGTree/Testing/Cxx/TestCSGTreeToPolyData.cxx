// SPDX-License-Identifier: BSD-3-Clause
// vtkCSGTreeToPolyData: on random trees of axis-aligned boxes the mesh volume equals the
// exact volume (the boxes' coordinates cut space into cells that are wholly in or out) for
// every grouping factor; outputs are closed and consistently oriented; a pixel picked in
// the reference renderer maps, by PrimitiveId and FaceId, to facets whose plane holds the
// hit point; OpenSCAD's $fn/$fa/$fs reach each primitive's tessellation through the reader
// and the optimizer; errors and abort.
#include "vtkCSGMeshChecks.h"
#include "vtkCSGReferenceRenderer.h"
#include "vtkCSGTreeOptimizer.h"
#include "vtkCSGTreeReader.h"
#include "vtkCSGTreeTestUtilities.h"
#include "vtkCSGTreeToPolyData.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "csgSceneOpenSCAD.h"
#include "csgTestRandom.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <set>

namespace
{
using csg::Vec3;
using vtkCSGTesting::Volume;
using vtkCSGTreeTest::Check;

vtkSmartPointer<vtkPolyData> Mesh(vtkCSGTree* tree, int grouping, int resolution = 32)
{
  vtkNew<vtkCSGTreeToPolyData> mesher;
  mesher->SetInputData(tree);
  mesher->SetGroupingFactor(grouping);
  mesher->SetResolution(resolution);
  mesher->Update();
  return mesher->GetOutput();
}

double Figure(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* array = mesh->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : -1.0;
}

/** Every edge walked once each way: closed and consistently oriented. */
bool IsClosed(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> walks;
  vtkIdType n;
  const vtkIdType* ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      ++walks[{ ids[k], ids[(k + 1) % n] }];
    }
  }
  for (const auto& [edge, count] : walks)
  {
    const auto back = walks.find({ edge.second, edge.first });
    if (count != 1 || back == walks.end() || back->second != 1)
    {
      return false;
    }
  }
  return mesh->GetNumberOfCells() > 0;
}

/** Exact volume of a tree of axis-aligned boxes, by the cells of their coordinates. */
double BoxTreeVolume(const csg::Scene& s)
{
  std::set<double> cuts[3];
  for (const csg::Primitive& p : s.Primitives)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      cuts[axis].insert(p.A[axis]);
      cuts[axis].insert(p.B[axis]);
    }
  }
  const std::vector<double> x(cuts[0].begin(), cuts[0].end()), y(cuts[1].begin(), cuts[1].end()),
    z(cuts[2].begin(), cuts[2].end());
  double volume = 0;
  for (size_t i = 0; i + 1 < x.size(); ++i)
  {
    for (size_t j = 0; j + 1 < y.size(); ++j)
    {
      for (size_t k = 0; k + 1 < z.size(); ++k)
      {
        const Vec3 centre(
          0.5 * (x[i] + x[i + 1]), 0.5 * (y[j] + y[j + 1]), 0.5 * (z[k] + z[k + 1]));
        if (s.Contains(s.Root, centre))
        {
          volume += (x[i + 1] - x[i]) * (y[j + 1] - y[j]) * (z[k + 1] - z[k]);
        }
      }
    }
  }
  return volume;
}

/**
 * n random boxes under a random tree. Coordinates are generic: coincident faces of boxes
 * are the kernel's coplanar cases (Filters/Boolean/Kernel/Testing/TestCoplanarInputs).
 */
csg::Scene RandomBoxTree(std::mt19937_64& rng, int n)
{
  csg::Scene s;
  std::vector<int32_t> roots;
  for (int i = 0; i < n; ++i)
  {
    Vec3 lo, hi;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double a = csgtest::Uniform(rng, 0, 2), b = csgtest::Uniform(rng, 0, 2);
      lo[axis] = std::min(a, b);
      hi[axis] = std::max(a, b) + 0.25;
    }
    roots.push_back(s.AddLeaf(s.AddPrimitive(csg::MakeBox(lo, hi))));
  }
  while (roots.size() > 1)
  {
    const size_t a = rng() % roots.size();
    const int32_t left = roots[a];
    roots.erase(roots.begin() + static_cast<std::ptrdiff_t>(a));
    const size_t b = rng() % roots.size();
    const auto op = static_cast<csg::NodeType>(1 + rng() % 3);
    roots[b] = s.AddOperation(op, left, roots[b]);
  }
  s.Root = roots.front();
  return s;
}

bool TestBoxTreeVolumes()
{
  bool ok = true;
  std::mt19937_64 rng(11);
  int nonEmpty = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    const csg::Scene scene = RandomBoxTree(rng, 2 + trial % 9);
    vtkSmartPointer<vtkCSGTree> tree = vtkCSGTreeTest::MakeTree(scene);
    const double exact = BoxTreeVolume(tree->GetScene());
    nonEmpty += exact > 0;
    for (int g : { 0, 2, 3, 8 })
    {
      vtkSmartPointer<vtkPolyData> mesh = Mesh(tree, g);
      const double volume = mesh->GetNumberOfCells() ? Volume(mesh) : 0.0;
      const bool closed = exact == 0 || IsClosed(mesh);
      ok &= Check(std::fabs(volume - exact) <= 1e-9 * std::max(1.0, exact) && closed &&
          Figure(mesh, "Errors") == 0,
        "box tree " + std::to_string(trial) + ", G = " + std::to_string(g) + ": volume " +
          std::to_string(volume) + " vs exact " + std::to_string(exact) +
          (closed ? "" : ", not closed"));
    }
  }
  return ok && Check(nonEmpty >= 20, "too few non-empty box trees");
}

/** (A | B) - C by inclusion-exclusion: 15 - 2.25; binary needs 2 booleans, G = 0 one. */
bool TestKnownBoxes()
{
  csg::Scene s;
  const int32_t a = s.AddLeaf(s.AddPrimitive(csg::MakeBox(Vec3(0, 0, 0), Vec3(2, 2, 2))));
  const int32_t b = s.AddLeaf(s.AddPrimitive(csg::MakeBox(Vec3(1, 1, 1), Vec3(3, 3, 3))));
  const int32_t c = s.AddLeaf(s.AddPrimitive(csg::MakeBox(Vec3(0.5, -1, 0.5), Vec3(1.5, 4, 1.5))));
  s.Root = s.AddOperation(csg::NodeType::Difference, s.AddOperation(csg::NodeType::Union, a, b), c);
  vtkSmartPointer<vtkCSGTree> tree = vtkCSGTreeTest::MakeTree(s);
  vtkSmartPointer<vtkPolyData> binary = Mesh(tree, 2), nary = Mesh(tree, 0);
  bool ok = Check(std::fabs(Volume(binary) - 12.75) < 1e-12, "(A | B) - C binary volume");
  ok &= Check(std::fabs(Volume(nary) - 12.75) < 1e-12, "(A | B) - C n-ary volume");
  ok &= Check(Figure(binary, "Booleans") == 2 && Figure(nary, "Booleans") == 1, "boolean counts");
  ok &= Check(Figure(nary, "Seconds") >= 0, "Seconds");
  vtkDataArray* flipped = nary->GetCellData()->GetArray("Flipped");
  vtkDataArray* primitive = nary->GetCellData()->GetArray("PrimitiveId");
  for (vtkIdType k = 0; ok && k < nary->GetNumberOfCells(); ++k)
  {
    // Only the subtracted box shows its inside.
    ok &= Check((primitive->GetTuple1(k) == 2) == (flipped->GetTuple1(k) == 1), "Flipped");
  }
  return ok;
}

/** Ray-traced pixels of SmallScene land on mesh facets with the same ids. */
bool TestPickedPixels()
{
  vtkSmartPointer<vtkCSGTree> tree = vtkCSGTreeTest::MakeTree(vtkCSGTreeTest::SmallScene());
  vtkNew<vtkCSGReferenceRenderer> renderer;
  renderer->SetInputData(tree);
  renderer->SetWidth(64);
  renderer->SetHeight(48);
  renderer->SetPosition(3, -2, 4); // off-axis, so several box faces show
  renderer->Update();
  vtkImageData* image = renderer->GetOutput();
  vtkSmartPointer<vtkPolyData> mesh = Mesh(tree, 8, 128);
  bool ok = Check(IsClosed(mesh), "SmallScene mesh not closed");

  vtkFieldData* fd = image->GetFieldData();
  vtkNew<vtkCamera> camera;
  camera->SetPosition(fd->GetArray("CameraPosition")->GetTuple3(0));
  camera->SetFocalPoint(fd->GetArray("CameraFocalPoint")->GetTuple3(0));
  camera->SetViewUp(fd->GetArray("CameraViewUp")->GetTuple3(0));
  camera->SetViewAngle(fd->GetArray("CameraViewAngle")->GetTuple1(0));
  vtkDataArray* primitiveIds = image->GetPointData()->GetArray("PrimitiveId");
  vtkDataArray* faceIds = image->GetPointData()->GetArray("FaceId");
  vtkDataArray* depths = image->GetPointData()->GetArray("Depth");

  // Facets by (primitive, face), with their unit normal and offset.
  struct Plane
  {
    Vec3 Normal;
    double Offset;
    double Bounds[6];
  };
  std::map<std::pair<int, int>, std::vector<Plane>> planes;
  vtkDataArray* meshPrimitive = mesh->GetCellData()->GetArray("PrimitiveId");
  vtkDataArray* meshFace = mesh->GetCellData()->GetArray("FaceId");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    const Vec3 p0(mesh->GetPoint(ids[0])), p1(mesh->GetPoint(ids[1])), p2(mesh->GetPoint(ids[2]));
    Plane plane;
    plane.Normal = csg::Normalized(csg::Cross(p1 - p0, p2 - p0));
    plane.Offset = csg::Dot(plane.Normal, p0);
    mesh->GetCellBounds(c, plane.Bounds);
    planes[{ static_cast<int>(meshPrimitive->GetTuple1(c)),
             static_cast<int>(meshFace->GetTuple1(c)) }]
      .push_back(plane);
  }

  int flat = 0, curved = 0;
  for (int j = 0; j < 48; ++j)
  {
    for (int i = 0; i < 64; ++i)
    {
      const vtkIdType pixel = i + 64 * j;
      const int primitive = static_cast<int>(primitiveIds->GetTuple1(pixel));
      if (primitive < 0)
      {
        continue;
      }
      const int face = static_cast<int>(faceIds->GetTuple1(pixel));
      const csg::Ray ray = vtkCSGTreeTest::UnprojectedRay(camera, 64, 48, i, j);
      const Vec3 hit = ray.Origin + depths->GetTuple1(pixel) * ray.Direction;
      // Box faces are exact up to the float Depth (about 5 units away: 3e-7); curved ones
      // are off their chords by at most the sagitta (radius <= 0.8 at 128 segments: 2.5e-4).
      const bool isBox = tree->GetScene().Primitives[primitive].Type == csg::PrimitiveType::Box;
      const double tolerance = isBox ? 1e-6 : 1e-3;
      bool found = false;
      for (const Plane& plane : planes[{ primitive, face }])
      {
        bool inside = std::fabs(csg::Dot(plane.Normal, hit) - plane.Offset) <= tolerance;
        for (int axis = 0; inside && axis < 3; ++axis)
        {
          inside = hit[axis] >= plane.Bounds[2 * axis] - tolerance - 0.05 * !isBox &&
            hit[axis] <= plane.Bounds[2 * axis + 1] + tolerance + 0.05 * !isBox;
        }
        found |= inside;
      }
      (isBox ? flat : curved) += 1;
      ok &= Check(found,
        "pixel (" + std::to_string(i) + ", " + std::to_string(j) + "): primitive " +
          std::to_string(primitive) + " face " + std::to_string(face) + " has no facet there");
    }
  }
  return ok && Check(flat > 100 && curved > 50, "too few hit pixels");
}

/** $fn from an OpenSCAD file, kept by the optimizer; Resolution when turned off. */
bool TestOpenSCADFacets()
{
  std::ofstream("facets.csg") << "union() {\n  sphere($fn = 12, $fa = 12, $fs = 2, r = 1);\n"
                                 "  multmatrix([[1, 0, 0, 3], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, "
                                 "0, 1]]) cube(size = 1);\n}\n";
  // Disjoint spheres, each with its own controls: $fn = 12, $fn = 40, $fa = 6 with $fs = 0.5,
  // which OpenSCAD's rule makes ceil(min(360 / 6, 2 pi / 0.5)) = 13 fragments, and the
  // defaults on r = 1 scaled by 3: OpenSCAD sizes by the radius as written, max(5, 2 pi / 2).
  std::ofstream("mixed.csg")
    << "union() {\n  sphere($fn = 12, $fa = 12, $fs = 2, r = 1);\n"
       "  multmatrix([[1, 0, 0, 3], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])\n"
       "    sphere($fn = 40, $fa = 12, $fs = 2, r = 1);\n"
       "  multmatrix([[1, 0, 0, 6], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])\n"
       "    sphere($fn = 0, $fa = 6, $fs = 0.5, r = 1);\n"
       "  multmatrix([[3, 0, 0, 12], [0, 3, 0, 0], [0, 0, 3, 0], [0, 0, 0, 1]])\n"
       "    sphere($fn = 0, $fa = 12, $fs = 2, r = 1);\n}\n";
  vtkNew<vtkCSGTreeReader> reader;
  reader->SetFileName("facets.csg");
  vtkNew<vtkCSGTreeOptimizer> optimizer;
  optimizer->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkCSGTreeToPolyData> mesher;
  mesher->SetInputConnection(optimizer->GetOutputPort());
  mesher->Update();
  bool ok = Check(reader->GetOutput()->GetOpenSCADFacets().size() == 2, "facets read");
  // A 12-gon sphere, apart from the cube: 6 rings of 12 vertices.
  auto sphereVertices = [&]() {
    vtkPolyData* out = mesher->GetOutput();
    int n = 0;
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      const Vec3 q(out->GetPoint(p));
      n += std::fabs(csg::Norm(q) - 1) < 1e-9;
    }
    return n;
  };
  ok &= Check(sphereVertices() == 72,
    "$fn = 12 gives 72 sphere vertices, not " + std::to_string(sphereVertices()));
  mesher->UseOpenSCADFacetsOff();
  mesher->SetResolution(16);
  mesher->Update();
  ok &= Check(sphereVertices() == 8 * 16, "Resolution 16 gives 8 rings of 16");

  int warnings = 0;
  vtkNew<vtkCallbackCommand> countWarnings;
  countWarnings->SetClientData(&warnings);
  countWarnings->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void*) { ++*static_cast<int*>(clientData); });
  reader->SetFileName("mixed.csg");
  mesher->UseOpenSCADFacetsOn();
  mesher->AddObserver(vtkCommand::WarningEvent, countWarnings);
  mesher->Update();
  // Points of each primitive's facets: rings of fragments, (fragments + 1) / 2 of them.
  vtkPolyData* out = mesher->GetOutput();
  vtkDataArray* primitiveIds = out->GetCellData()->GetArray("PrimitiveId");
  std::map<int, std::set<vtkIdType>> points;
  for (vtkIdType c = 0; primitiveIds && c < out->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    out->GetCellPoints(c, n, ids);
    points[static_cast<int>(primitiveIds->GetTuple1(c))].insert(ids, ids + n);
  }
  const size_t expected[4] = { 6 * 12, 20 * 40, 7 * 13, 3 * 5 };
  for (int p = 0; p < 4; ++p)
  {
    ok &= Check(points[p].size() == expected[p],
      "mixed facets: primitive " + std::to_string(p) + " has " + std::to_string(points[p].size()) +
        " points, not " + std::to_string(expected[p]));
  }
  return ok && Check(warnings == 0, "mixed facets: no warning");
}

bool TestErrorsAndAbort()
{
  vtkNew<vtkCSGTreeTest::ErrorObserver> errors;
  vtkNew<vtkCSGTree> empty;
  vtkNew<vtkCSGTreeToPolyData> mesher;
  mesher->SetInputData(empty);
  mesher->AddObserver(vtkCommand::ErrorEvent, errors);
  mesher->Update();
  bool ok = Check(errors->Mentions("empty") && mesher->GetOutput()->GetNumberOfCells() == 0,
    "empty tree: error and empty output");

  // Abort at the first progress event: an empty output and no error.
  vtkSmartPointer<vtkCSGTree> tree = vtkCSGTreeTest::MakeTree(vtkCSGTreeTest::SmallScene());
  vtkNew<vtkCSGTreeToPolyData> aborted;
  aborted->SetInputData(tree);
  vtkNew<vtkCSGTreeTest::ErrorObserver> abortErrors;
  aborted->AddObserver(vtkCommand::ErrorEvent, abortErrors);
  vtkNew<vtkCallbackCommand> stop;
  stop->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
    static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
  });
  aborted->AddObserver(vtkCommand::ProgressEvent, stop);
  aborted->Update();
  ok &= Check(aborted->GetOutput()->GetNumberOfCells() == 0 && abortErrors->Errors.empty(),
    "abort: empty output, no error");

  // Observed progress is monotone and ends at 1.
  std::vector<double> fractions;
  vtkNew<vtkCallbackCommand> record;
  record->SetClientData(&fractions);
  record->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
    static_cast<std::vector<double>*>(clientData)->push_back(*static_cast<double*>(callData));
  });
  vtkNew<vtkCSGTreeToPolyData> observed;
  observed->SetInputData(tree);
  observed->SetGroupingFactor(2);
  observed->AddObserver(vtkCommand::ProgressEvent, record);
  observed->Update();
  ok &= Check(std::is_sorted(fractions.begin(), fractions.end()) && !fractions.empty() &&
      fractions.back() == 1.0,
    "progress monotone up to 1");
  return ok;
}
}

int TestCSGTreeToPolyData(int, char*[])
{
  bool ok = TestKnownBoxes();
  ok &= TestBoxTreeVolumes();
  ok &= TestPickedPixels();
  ok &= TestOpenSCADFacets();
  ok &= TestErrorsAndAbort();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
