// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg visualhull`: the visual hull of calibrated silhouette images, all viewing cones
// intersected in one n-ary boolean.
#include "vtkcsgCommands.h"
#include "vtkcsgMeshIO.h"
#include "vtkcsgMessages.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkVisualHull.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

namespace vtkcsg
{
namespace
{
struct VisualHullArguments
{
  std::string Images;
  std::string Cameras;
  std::string Output;
  std::string Stats;
  double Tolerance = 1;
  double Threshold = 127;
  bool Invert = false;
  std::optional<double> Near, Far;
  std::vector<double> Box;
  int Threads = 0;
};

void PrintUsage(std::ostream& os)
{
  os << "usage: vtkcsg visualhull --images DIR --cameras FILE -o OUT\n"
        "         (--near N --far F | --box x0,y0,z0,x1,y1,z1) [options]\n"
        "\n"
        "Visual hull of calibrated silhouettes: one viewing cone per image, all intersected\n"
        "in one n-ary boolean (QuickCSG 9.1). Prints the figures.\n"
        "\n"
        "  --images DIR           folder of the images the cameras name\n"
        "  --cameras FILE         camera file: .json (vtkcsg views writes one) or a\n"
        "                         Middlebury _par.txt\n"
        "  -o, --output OUT       the hull: .ply .stl .obj .vtp or .off\n"
        "  --near N --far F       depth range of every cone along its optical axis\n"
        "  --box x0,y0,z0,x1,y1,z1  or the cones over this box's depths, the hull clipped to it\n"
        "  --tolerance PX         polygon simplification of the outlines (default 1 pixel)\n"
        "  --threshold T          foreground above this grey value (default 127)\n"
        "  --invert               foreground below it (dark object, light background)\n"
        "  --threads N            worker threads of the boolean (default 0: all)\n"
        "  --stats FILE.json      write the figures as JSON\n"
        "  -h, --help             this text\n";
}

double ParseNumber(const std::string& option, const std::string& text)
{
  size_t used = 0;
  double value = 0;
  try
  {
    value = std::stod(text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value))
  {
    throw UsageError(option + " needs a number, not '" + text + "'");
  }
  return value;
}

// Returns false when help was asked for.
bool ParseArguments(int argc, char* argv[], VisualHullArguments& args)
{
  const bool parsed =
    CommandLine("visualhull")
      .AddOption({ "--images" }, [&](const std::string&, const std::string& v) { args.Images = v; })
      .AddOption(
        { "--cameras" }, [&](const std::string&, const std::string& v) { args.Cameras = v; })
      .AddOption(
        { "-o", "--output" }, [&](const std::string&, const std::string& v) { args.Output = v; })
      .AddOption({ "--stats" }, [&](const std::string&, const std::string& v) { args.Stats = v; })
      .AddOption({ "--tolerance" },
        [&](const std::string& o, const std::string& v) { args.Tolerance = ParseNumber(o, v); })
      .AddOption({ "--threshold" },
        [&](const std::string& o, const std::string& v) { args.Threshold = ParseNumber(o, v); })
      .AddFlag({ "--invert" }, [&] { args.Invert = true; })
      .AddOption({ "--near" },
        [&](const std::string& o, const std::string& v) { args.Near = ParseNumber(o, v); })
      .AddOption({ "--far" },
        [&](const std::string& o, const std::string& v) { args.Far = ParseNumber(o, v); })
      .AddOption({ "--box" },
        [&](const std::string& o, const std::string& v) {
          std::stringstream list(v);
          for (std::string item; std::getline(list, item, ',');)
          {
            args.Box.push_back(ParseNumber(o, item));
          }
          if (args.Box.size() != 6)
          {
            throw UsageError("--box needs 6 numbers x0,y0,z0,x1,y1,z1");
          }
        })
      .AddOption({ "--threads" },
        [&](const std::string& o, const std::string& v) {
          args.Threads = static_cast<int>(ParseNumber(o, v));
        })
      .Parse(argc, argv);
  if (!parsed)
  {
    return false;
  }
  if (args.Images.empty() || args.Cameras.empty() || args.Output.empty())
  {
    throw UsageError("--images DIR, --cameras FILE and -o OUT are required");
  }
  if (!IsMeshFileName(args.Output))
  {
    throw UsageError("'" + args.Output + "': unknown extension (use .ply .stl .obj .vtp or .off)");
  }
  const bool depths = args.Near.has_value() && args.Far.has_value();
  if (args.Box.empty() != depths || args.Near.has_value() != args.Far.has_value())
  {
    throw UsageError("give either --near N --far F or --box x0,y0,z0,x1,y1,z1");
  }
  if (!(args.Tolerance >= 0) || !(args.Threshold >= 0 && args.Threshold <= 255))
  {
    throw UsageError("--tolerance must be >= 0 and --threshold in [0, 255]");
  }
  return true;
}

}

int RunVisualHull(int argc, char* argv[])
{
  VisualHullArguments args;
  if (!ParseArguments(argc, argv, args))
  {
    PrintUsage(std::cout);
    return 0;
  }
  MessageWindow* messages = MessageWindow::Install();

  vtkNew<vtkVisualHull> hull;
  hull->SetCameraFileName(args.Cameras.c_str());
  hull->SetImageDirectory(args.Images.c_str());
  hull->SetTolerance(args.Tolerance);
  hull->SetThreshold(args.Threshold);
  hull->SetInvert(args.Invert);
  hull->SetNumberOfThreads(args.Threads);
  if (args.Box.empty())
  {
    hull->SetNearDepth(*args.Near);
    hull->SetFarDepth(*args.Far);
  }
  else
  {
    hull->UseBoundingBoxOn();
    hull->SetBounds(args.Box[0], args.Box[3], args.Box[1], args.Box[4], args.Box[2], args.Box[5]);
  }
  {
    LibraryOutputSilencer imageDecoders;
    hull->Update();
  }
  messages->ThrowIfError("");
  vtkPolyData* output = hull->GetOutput();

  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(output);
  mass->Update();
  nlohmann::json stats;
  stats["cones"] = static_cast<long long>(FieldValue(output, "Cones"));
  stats["cone_facets"] = static_cast<long long>(FieldValue(output, "ConeFacets"));
  stats["time_s"] = FieldValue(output, "TotalSeconds");
  stats["stages"] = { { "silhouettes", FieldValue(output, "SilhouetteSeconds") },
    { "cones", FieldValue(output, "ConeSeconds") },
    { "boolean", FieldValue(output, "BooleanSeconds") },
    { "topology", FieldValue(output, "TopologySeconds") },
    { "kd_vertices", FieldValue(output, "KdVerticesSeconds") },
    { "facets", FieldValue(output, "FacetsSeconds") } };
  stats["output_triangles"] = static_cast<long long>(output->GetNumberOfPolys());
  stats["output_points"] = static_cast<long long>(output->GetNumberOfPoints());
  stats["volume"] = mass->GetVolume();
  stats["errors"] = static_cast<long long>(FieldValue(output, "Errors"));
  messages->ThrowIfError("volume");

  const nlohmann::json& s = stats["stages"];
  std::cout << std::setprecision(6) << "cones              " << stats["cones"] << " ("
            << stats["cone_facets"] << " facets)\n"
            << "time_s             " << stats["time_s"].get<double>() << "\n"
            << "  silhouettes      " << s["silhouettes"].get<double>() << "\n"
            << "  cones            " << s["cones"].get<double>() << "\n"
            << "  boolean          " << s["boolean"].get<double>() << " (topology "
            << s["topology"].get<double>() << ", kd_vertices " << s["kd_vertices"].get<double>()
            << ", facets " << s["facets"].get<double>() << ")\n"
            << "output_triangles   " << stats["output_triangles"] << "\n"
            << "volume             " << stats["volume"].get<double>() << "\n"
            << "errors             " << stats["errors"] << "\n";
  WriteMesh(output, args.Output, messages);
  std::cout << "wrote              " << args.Output << std::endl;
  if (!args.Stats.empty())
  {
    std::ofstream file(args.Stats);
    file << stats.dump(2) << "\n";
    if (!file.flush())
    {
      throw Error("'" + args.Stats + "': cannot write the statistics");
    }
  }
  return 0;
}
}
