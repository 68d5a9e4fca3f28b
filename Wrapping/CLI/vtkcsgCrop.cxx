// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg crop`: the points of a cloud inside (or outside) a CSG solid (vtkCSGPointClassifier).
#include "vtkcsgCloudIO.h"
#include "vtkcsgCommands.h"
#include "vtkcsgMeshIO.h"
#include "vtkcsgMessages.h"
#include "vtkcsgSceneIO.h"

#include "vtkCSGPointClassifier.h"
#include "vtkCSGTree.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <chrono>
#include <iomanip>
#include <iostream>

namespace vtkcsg
{
namespace
{
struct CropArguments
{
  std::string Solid, Points, Output, Stats;
  bool Outside = false;
  int Threads = 0;
};

void PrintUsage(std::ostream& os)
{
  os << "usage: vtkcsg crop SOLID --points IN -o OUT [options]\n"
        "\n"
        "Keeps the points of a cloud that lie inside a solid: a CSG scene (.csg.json,\n"
        "OpenSCAD .csg or .scad; its primitives decide, the tree pruned per block of points) or a\n"
        "closed mesh (.ply .stl .obj .vtp .off; its exact winding number decides). Points\n"
        "with a NaN coordinate are skipped. Clouds are .pcd (ascii, binary or\n"
        "binary_compressed, every field kept; written back as read), .ply (coordinates,\n"
        "normals and colours), .vtp or .xyz.\n"
        "\n"
        "  --points IN             the cloud\n"
        "  -o, --output OUT        the points kept\n"
        "  --outside               keep the points outside instead\n"
        "  --threads N             worker threads (default 0: all)\n"
        "  --stats FILE.json       write the figures as JSON\n"
        "  -h, --help              this text\n";
}

bool ParseArguments(int argc, char* argv[], CropArguments& args)
{
  const bool parsed =
    CommandLine("crop")
      .AddOption({ "--points" }, [&](const std::string&, const std::string& v) { args.Points = v; })
      .AddOption(
        { "-o", "--output" }, [&](const std::string&, const std::string& v) { args.Output = v; })
      .AddOption({ "--stats" }, [&](const std::string&, const std::string& v) { args.Stats = v; })
      .AddFlag({ "--outside" }, [&] { args.Outside = true; })
      .AddOption({ "--threads" },
        [&](const std::string& o, const std::string& v) {
          args.Threads = static_cast<int>(ParseInteger(o, v, 0));
        })
      .OnWord(CommandLine::One(args.Solid, "SOLID"))
      .Parse(argc, argv);
  if (!parsed)
  {
    return false;
  }
  if (args.Solid.empty())
  {
    throw UsageError("give a SOLID (see vtkcsg crop --help)");
  }
  if (args.Points.empty())
  {
    throw UsageError("--points IN is required");
  }
  if (args.Output.empty())
  {
    throw UsageError("-o OUT is required");
  }
  for (const std::string* cloud : { &args.Points, &args.Output })
  {
    if (!IsCloudFileName(*cloud))
    {
      throw UsageError(
        "'" + *cloud + "': unknown point cloud extension (use .pcd .ply .vtp or .xyz)");
    }
  }
  return true;
}
}

int RunCrop(int argc, char* argv[])
{
  CropArguments args;
  if (!ParseArguments(argc, argv, args))
  {
    PrintUsage(std::cout);
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  MessageWindow* messages = MessageWindow::Install();
  // A mesh extension names a closed mesh; anything else a scene file.
  vtkSmartPointer<vtkDataObject> solid;
  if (IsMeshFileName(args.Solid))
  {
    solid = ReadMesh(args.Solid, messages);
  }
  else
  {
    solid = ReadScene(args.Solid, messages);
  }
  vtkSmartPointer<vtkPolyData> cloud = ReadCloud(args.Points, messages);

  vtkNew<vtkCSGPointClassifier> classifier;
  classifier->SetInputData(cloud);
  classifier->SetSolidData(solid);
  classifier->SetInsideOut(args.Outside);
  classifier->SetNumberOfThreads(args.Threads);
  classifier->GenerateVerticesOff();
  classifier->Update();
  messages->ThrowIfError("'" + args.Solid + "'");
  vtkPolyData* kept = classifier->GetOutput();
  // The DATA kind of a .pcd read, for a .pcd written.
  if (vtkAbstractArray* kind = cloud->GetFieldData()->GetAbstractArray("PCDData"))
  {
    kept->GetFieldData()->AddArray(kind);
  }
  WriteCloud(kept, args.Output, messages);
  messages->ThrowIfError("'" + args.Output + "'"); // and prints the writer's warnings
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;

  nlohmann::json stats;
  stats["solid"] = args.Solid;
  stats["points"] = args.Points;
  stats["outside"] = args.Outside;
  stats["points_in"] = static_cast<long long>(FieldValue(kept, "PointsInside"));
  stats["points_out"] = static_cast<long long>(FieldValue(kept, "PointsOutside"));
  stats["points_skipped"] = static_cast<long long>(FieldValue(kept, "PointsSkipped"));
  stats["points_written"] = static_cast<long long>(kept->GetNumberOfPoints());
  stats["classify_s"] = FieldValue(kept, "Seconds");
  stats["time_s"] = elapsed.count();
  std::cout << std::setprecision(6) << "points_in          " << stats["points_in"] << "\n"
            << "points_out         " << stats["points_out"] << "\n"
            << "points_skipped     " << stats["points_skipped"] << "\n"
            << "time_s             " << stats["time_s"].get<double>() << "\n"
            << "wrote              " << args.Output << " (" << stats["points_written"] << " points)"
            << std::endl;
  if (!args.Stats.empty())
  {
    WriteStats(stats, args.Stats);
  }
  return 0;
}
}
