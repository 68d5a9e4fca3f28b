// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg mesh`: a scene file as its exact boundary mesh (vtkCSGTreeToPolyData).
#include "vtkcsgCommands.h"
#include "vtkcsgMeshIO.h"
#include "vtkcsgMessages.h"
#include "vtkcsgSceneIO.h"

#include "vtkCSGTree.h"
#include "vtkCSGTreeToPolyData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include <chrono>
#include <iomanip>
#include <iostream>

namespace vtkcsg
{
namespace
{
struct MeshArguments
{
  std::string Input, Output, Stats;
  int Resolution = 0; // 0: not given, the filter's default or the file's $fn/$fa/$fs
  int Grouping = 8;
  int Threads = 0;
};

void PrintUsage(std::ostream& os)
{
  os << "usage: vtkcsg mesh SCENE -o OUT.stl [options]\n"
        "\n"
        "Meshes a CSG scene (.csg.json, OpenSCAD .csg, or .scad through openscad): every\n"
        "primitive tessellated into a closed polyhedron, the tree evaluated with n-ary\n"
        "booleans. OpenSCAD\n"
        "files are tessellated with their $fn/$fa/$fs unless --resolution is given.\n"
        "OUT is .stl, .ply, .obj, .vtp or .off. Prints the figures.\n"
        "\n"
        "  -o, --output OUT        the mesh\n"
        "  --resolution N          segments of a full circle (default 32)\n"
        "  --grouping G            grouping factor: subtrees of G meshes or more are\n"
        "                          computed at once (default 8; 2 binary, 0 infinity)\n"
        "  --threads N             worker threads (default 0: all)\n"
        "  --stats FILE.json       write the figures as JSON\n"
        "  -h, --help              this text\n";
}

// Returns false when help was asked for.
bool ParseArguments(int argc, char* argv[], MeshArguments& args)
{
  const bool parsed =
    CommandLine("mesh")
      .AddOption(
        { "-o", "--output" }, [&](const std::string&, const std::string& v) { args.Output = v; })
      .AddOption({ "--stats" }, [&](const std::string&, const std::string& v) { args.Stats = v; })
      .AddOption({ "--resolution" },
        [&](const std::string& o, const std::string& v) {
          args.Resolution = static_cast<int>(ParseInteger(o, v, 3));
        })
      .AddOption({ "--grouping" },
        [&](const std::string& o, const std::string& v) {
          args.Grouping = static_cast<int>(ParseInteger(o, v, 0));
        })
      .AddOption({ "--threads" },
        [&](const std::string& o, const std::string& v) {
          args.Threads = static_cast<int>(ParseInteger(o, v, 0));
        })
      .OnWord(CommandLine::One(args.Input, "SCENE"))
      .Parse(argc, argv);
  if (!parsed)
  {
    return false;
  }
  if (args.Input.empty())
  {
    throw UsageError("give a SCENE (see vtkcsg mesh --help)");
  }
  if (args.Output.empty())
  {
    throw UsageError("-o OUT.stl is required");
  }
  if (!IsMeshFileName(args.Output))
  {
    throw UsageError(
      "'" + args.Output + "': unknown mesh extension (use .stl .ply .obj .vtp or .off)");
  }
  return true;
}

}

int RunMesh(int argc, char* argv[])
{
  MeshArguments args;
  if (!ParseArguments(argc, argv, args))
  {
    PrintUsage(std::cout);
    return 0;
  }
  MessageWindow* messages = MessageWindow::Install();
  vtkSmartPointer<vtkCSGTree> tree = ReadScene(args.Input, messages);

  vtkNew<vtkCSGTreeToPolyData> mesher;
  mesher->SetInputData(tree);
  if (args.Resolution > 0)
  {
    mesher->SetResolution(args.Resolution);
    mesher->UseOpenSCADFacetsOff();
  }
  mesher->SetGroupingFactor(args.Grouping);
  mesher->SetNumberOfThreads(args.Threads);
  const auto start = std::chrono::steady_clock::now();
  mesher->Update();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  messages->ThrowIfError("");
  vtkPolyData* output = mesher->GetOutput();

  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(output);
  triangles->Update();
  double volume = 0;
  if (triangles->GetOutput()->GetNumberOfPolys() > 0)
  {
    vtkNew<vtkMassProperties> mass;
    mass->SetInputConnection(triangles->GetOutputPort());
    mass->Update();
    volume = mass->GetVolume();
  }
  messages->ThrowIfError("volume");

  nlohmann::json stats;
  stats["input"] = args.Input;
  stats["primitives"] = static_cast<long long>(tree->GetNumberOfPrimitives());
  stats["grouping"] = args.Grouping;
  stats["openscad_facets"] = args.Resolution == 0 && !tree->GetOpenSCADFacets().empty();
  stats["resolution"] = mesher->GetResolution();
  stats["booleans"] = static_cast<long long>(FieldValue(output, "Booleans"));
  stats["whole_tree_at_once"] = FieldValue(output, "WholeTreeAtOnce") != 0;
  stats["errors"] = static_cast<long long>(FieldValue(output, "Errors"));
  stats["kernel_s"] = FieldValue(output, "Seconds");
  stats["time_s"] = elapsed.count();
  stats["output_triangles"] = static_cast<long long>(triangles->GetOutput()->GetNumberOfPolys());
  stats["output_points"] = static_cast<long long>(output->GetNumberOfPoints());
  stats["volume"] = volume;
  std::cout << std::setprecision(6) << "primitives         " << stats["primitives"] << "\n"
            << "booleans           " << stats["booleans"] << " (grouping " << args.Grouping
            << (stats["whole_tree_at_once"].get<bool>()
                   ? "; a rounded intermediate result refused: the whole tree again at once"
                   : "")
            << ")\n"
            << "time_s             " << stats["time_s"].get<double>() << "\n"
            << "output_triangles   " << stats["output_triangles"] << "\n"
            << "errors             " << stats["errors"] << "\n"
            << "volume             " << std::setprecision(12) << volume << "\n";

  WriteMesh(output, args.Output, messages);
  std::cout << "wrote              " << args.Output << std::endl;
  if (!args.Stats.empty())
  {
    WriteStats(stats, args.Stats);
  }
  return 0;
}
}
