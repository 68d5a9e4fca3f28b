// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg surface`: a scan's points to a closed solid the exact boolean takes
// (vtkCSGSurfaceReconstruction: PCL normals and Poisson, cleaned by CGAL).
#include "vtkcsgCloudIO.h"
#include "vtkcsgCommands.h"
#include "vtkcsgMeshIO.h"
#include "vtkcsgMessages.h"
#include "vtkcsgSceneIO.h"

#include "vtkCSGSurfaceReconstruction.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <chrono>
#include <iomanip>
#include <iostream>

namespace vtkcsg
{
namespace
{
struct SurfaceArguments
{
  std::string Cloud, Output, Stats;
  int Depth = 0, Neighbours = 0, Threads = 0; // 0: the filter's defaults
  std::vector<double> Viewpoint;
};

void PrintUsage(std::ostream& os)
{
  os << "usage: vtkcsg surface CLOUD -o MESH [options]\n"
        "\n"
        "A closed solid from a scan, ready for `vtkcsg boolean`: the cloud's normals (a .pcd's\n"
        "normal_x normal_y normal_z, a .ply's or .vtp's normals) or, without them, normals\n"
        "estimated by PCL from each point's nearest neighbours; PCL's Poisson reconstruction;\n"
        "then CGAL keeps the largest piece, fills the holes the reconstruction left, orients it\n"
        "outward and checks that it does not intersect itself. Points with a NaN coordinate are "
        "skipped. Prints the figures.\n"
        "\n"
        "  -o, --output MESH       the solid: .ply .stl .obj .vtp or .off\n"
        "  --depth N               Poisson octree depth, 1 to 12 (default 8): detail down to\n"
        "                          the cloud's box over 2^N\n"
        "  --neighbours K          neighbours of each point for its estimated normal (default 16)\n"
        "  --viewpoint X,Y,Z       estimated normals point toward this sensor position (a depth\n"
        "                          frame); default: away from the cloud's centroid (an object\n"
        "                          scanned all round)\n"
        "  --threads N             worker threads (default 0: all)\n"
        "  --stats FILE.json       write the figures as JSON\n"
        "  -h, --help              this text\n";
}

bool ParseArguments(int argc, char* argv[], SurfaceArguments& args)
{
  const bool parsed =
    CommandLine("surface")
      .AddOption(
        { "-o", "--output" }, [&](const std::string&, const std::string& v) { args.Output = v; })
      .AddOption({ "--stats" }, [&](const std::string&, const std::string& v) { args.Stats = v; })
      .AddOption({ "--depth" },
        [&](const std::string& o, const std::string& v) {
          args.Depth = static_cast<int>(ParseInteger(o, v, 1));
          if (args.Depth > 12)
          {
            throw UsageError("--depth must be from 1 to 12");
          }
        })
      .AddOption({ "--neighbours" },
        [&](const std::string& o, const std::string& v) {
          args.Neighbours = static_cast<int>(ParseInteger(o, v, 3));
        })
      .AddOption({ "--viewpoint" },
        [&](const std::string& o, const std::string& v) {
          args.Viewpoint = ParseNumbers(o, v, 3, ',');
        })
      .AddOption({ "--threads" },
        [&](const std::string& o, const std::string& v) {
          args.Threads = static_cast<int>(ParseInteger(o, v, 0));
        })
      .OnWord(CommandLine::One(args.Cloud, "CLOUD"))
      .Parse(argc, argv);
  if (!parsed)
  {
    return false;
  }
  if (args.Cloud.empty())
  {
    throw UsageError("give a CLOUD (see vtkcsg surface --help)");
  }
  if (args.Output.empty())
  {
    throw UsageError("-o MESH is required");
  }
  if (!IsCloudFileName(args.Cloud))
  {
    throw UsageError(
      "'" + args.Cloud + "': unknown point cloud extension (use .pcd .ply .vtp or .xyz)");
  }
  if (!IsMeshFileName(args.Output))
  {
    throw UsageError("'" + args.Output + "': unknown extension (use .ply .stl .obj .vtp or .off)");
  }
  return true;
}

}

int RunSurface(int argc, char* argv[])
{
  SurfaceArguments args;
  if (!ParseArguments(argc, argv, args))
  {
    PrintUsage(std::cout);
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  MessageWindow* messages = MessageWindow::Install();
  vtkSmartPointer<vtkPolyData> cloud = ReadCloud(args.Cloud, messages);

  vtkNew<vtkCSGSurfaceReconstruction> surface;
  surface->SetInputData(cloud);
  if (args.Depth > 0)
  {
    surface->SetDepth(args.Depth);
  }
  if (args.Neighbours > 0)
  {
    surface->SetNormalNeighbours(args.Neighbours);
  }
  if (!args.Viewpoint.empty())
  {
    surface->UseViewpointOn();
    surface->SetViewpoint(args.Viewpoint.data());
  }
  surface->SetNumberOfThreads(args.Threads);
  surface->Update();
  messages->ThrowIfError("'" + args.Cloud + "'");
  vtkPolyData* solid = surface->GetOutput();
  WriteMesh(solid, args.Output, messages);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;

  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(solid);
  mass->Update();
  nlohmann::json stats;
  stats["cloud"] = args.Cloud;
  stats["points"] = static_cast<long long>(cloud->GetNumberOfPoints());
  stats["depth"] = surface->GetDepth();
  stats["normals_estimated"] = FieldValue(solid, "NormalsEstimated") != 0;
  stats["poisson_triangles"] = static_cast<long long>(FieldValue(solid, "PoissonTriangles"));
  stats["removed_components"] = static_cast<long long>(FieldValue(solid, "RemovedComponents"));
  stats["removed_triangles"] = static_cast<long long>(FieldValue(solid, "RemovedTriangles"));
  stats["filled_holes"] = static_cast<long long>(FieldValue(solid, "FilledHoles"));
  stats["output_triangles"] = static_cast<long long>(solid->GetNumberOfPolys());
  stats["volume"] = mass->GetVolume();
  stats["stages"] = { { "normals", FieldValue(solid, "NormalsSeconds") },
    { "poisson", FieldValue(solid, "ReconstructionSeconds") },
    { "cleaning", FieldValue(solid, "CleaningSeconds") } };
  stats["time_s"] = elapsed.count();
  const nlohmann::json& s = stats["stages"];
  std::cout << std::setprecision(6) << "points             " << stats["points"] << "\n"
            << "normals            " << (stats["normals_estimated"] ? "estimated" : "given") << "\n"
            << "poisson_triangles  " << stats["poisson_triangles"] << "\n"
            << "removed            " << stats["removed_components"] << " components, "
            << stats["removed_triangles"] << " triangles; filled_holes " << stats["filled_holes"]
            << "\n"
            << "output_triangles   " << stats["output_triangles"] << "\n"
            << "volume             " << stats["volume"].get<double>() << "\n"
            << "time_s             " << stats["time_s"].get<double>() << " (normals "
            << s["normals"].get<double>() << ", poisson " << s["poisson"].get<double>()
            << ", cleaning " << s["cleaning"].get<double>() << ")\n"
            << "wrote              " << args.Output << std::endl;
  if (!args.Stats.empty())
  {
    WriteStats(stats, args.Stats);
  }
  return 0;
}
}
