// SPDX-License-Identifier: BSD-3-Clause
// vtkCSGTreeReader and vtkCSGTreeWriter: a small .csg.json written here, a write/read
// round trip, an OpenSCAD .csg, and malformed or missing files, each of which must give
// an error event naming the problem and an empty tree, without crashing.
#include "vtkCSGTreeReader.h"
#include "vtkCSGTreeTestUtilities.h"
#include "vtkCSGTreeWriter.h"

#include "vtkNew.h"

#include <fstream>

namespace
{
using vtkCSGTreeTest::Check;

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

const char* const SmallJSON = R"({"format": "vtkcsg-scene", "version": 1,
  "primitives": [{"type": "box", "min": [0, 0, 0], "max": [2, 1, 1]},
                 {"type": "sphere", "center": [2, 1, 1], "radius": 0.5},
                 {"type": "cylinder", "p0": [0.5, 0.5, -1], "p1": [0.5, 0.5, 2], "radius": 0.25}],
  "nodes": [{"prim": 0}, {"prim": 1}, {"prim": 2}, {"op": "difference", "children": [0, 1, 2]}],
  "root": 3})";

struct BadFile
{
  const char* Name;
  std::string Text; // not written when empty
  const char* Message;
};
}

int TestCSGTreeReader(int, char*[])
{
  bool ok = true;

  WriteText("small.csg.json", SmallJSON);
  vtkNew<vtkCSGTreeReader> reader;
  reader->SetFileName("small.csg.json");
  reader->Update();
  vtkCSGTree* tree = reader->GetOutput();
  // The file's 4 nodes plus the inner node of the 3-child difference.
  ok &= Check(
    tree->GetNumberOfPrimitives() == 3 && tree->GetNumberOfNodes() == 5 && tree->GetHeight() == 2,
    "the small JSON scene");
  double b[6];
  tree->GetBounds(b);
  ok &= Check(b[0] == 0 && b[1] == 2 && b[2] == 0 && b[3] == 1 && b[4] == 0 && b[5] == 1,
    "its bounds are the box's");

  vtkNew<vtkCSGTreeWriter> writer;
  writer->SetInputConnection(reader->GetOutputPort());
  writer->SetFileName("round-trip.csg.json");
  ok &= Check(writer->Write() == 1, "Write succeeds");
  vtkNew<vtkCSGTreeReader> again;
  again->SetFileName("round-trip.csg.json");
  again->Update();
  double c[6];
  again->GetOutput()->GetBounds(c);
  ok &= Check(again->GetOutput()->GetNumberOfNodes() == 5 && std::equal(b, b + 6, c),
    "the written file reads back");

  WriteText("small.csg",
    "// from openscad -o small.csg\n"
    "difference() {\n  cube(size = [1, 1, 1], center = false);\n"
    "  multmatrix([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [0, 0, 0, 1]]) {\n"
    "    sphere($fn = 0, $fa = 12, $fs = 2, r = 0.5);\n  }\n}\n");
  vtkNew<vtkCSGTreeReader> scad;
  scad->SetFileName("small.csg");
  scad->Update();
  scad->GetOutput()->GetBounds(c);
  ok &= Check(scad->GetOutput()->GetNumberOfPrimitives() == 2 && c[1] == 1 && c[5] == 1,
    "the OpenSCAD scene");

  const BadFile bad[] = {
    { "truncated.csg.json", "{\"format\": \"vtkcsg-scene\", ", "truncated.csg.json" },
    { "not-a-scene.json", "{\"format\": \"mesh\", \"version\": 1}", "format" },
    { "bad-radius.csg.json",
      R"({"format": "vtkcsg-scene", "version": 1, "primitives": [{"type": "sphere", "center": [0, 0, 0], "radius": -1}], "nodes": [{"prim": 0}], "root": 0})",
      "/primitives/0/radius" },
    { "bad-child.csg.json",
      R"({"format": "vtkcsg-scene", "version": 1, "primitives": [{"type": "sphere", "center": [0, 0, 0], "radius": 1}], "nodes": [{"prim": 0}, {"op": "union", "children": [0, 7]}], "root": 1})",
      "/nodes/1" },
    { "polyhedron.csg", "polyhedron(points = [[0, 0, 0]], faces = [[0]]);\n", "polyhedron" },
    { "missing.csg.json", "", "cannot open" },
    { "scene.txt", "{}", "unknown extension" },
  };
  for (const BadFile& file : bad)
  {
    if (!file.Text.empty())
    {
      WriteText(file.Name, file.Text);
    }
    vtkNew<vtkCSGTreeReader> failing;
    vtkNew<vtkCSGTreeTest::ErrorObserver> observer;
    failing->AddObserver(vtkCommand::ErrorEvent, observer);
    failing->SetFileName(file.Name);
    failing->Update();
    const std::string name = file.Name;
    ok &= Check(observer->Mentions(file.Message),
      name + ": the error mentions '" + file.Message + "'" +
        (observer->Errors.empty() ? ", no error" : ", got: " + observer->Errors.front()));
    ok &= Check(failing->GetOutput()->IsEmpty() && failing->GetOutput()->GetNumberOfNodes() == 0,
      name + ": an empty tree");
  }

  // A reader that failed recovers once its file is fixed.
  vtkNew<vtkCSGTreeReader> fixed;
  vtkNew<vtkCSGTreeTest::ErrorObserver> observer;
  fixed->AddObserver(vtkCommand::ErrorEvent, observer);
  fixed->SetFileName("truncated.csg.json");
  fixed->Update();
  fixed->SetFileName("small.csg.json");
  fixed->Update();
  ok &= Check(fixed->GetOutput()->GetNumberOfPrimitives() == 3, "a good file after a bad one");

  vtkNew<vtkCSGTreeWriter> noInput;
  vtkNew<vtkCSGTreeTest::ErrorObserver> writeErrors;
  noInput->AddObserver(vtkCommand::ErrorEvent, writeErrors);
  noInput->SetInputData(vtkNew<vtkCSGTree>());
  noInput->SetFileName("empty.csg.json");
  noInput->Write();
  ok &= Check(writeErrors->Mentions("no tree"), "writing an empty tree is an error");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
