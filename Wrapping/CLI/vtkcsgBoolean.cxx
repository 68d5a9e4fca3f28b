// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg boolean`: the n-ary boolean of mesh files or of a generated paper case.
#include "vtkcsgCommands.h"
#include "vtkcsgMeshIO.h"
#include "vtkcsgMessages.h"

#include "csgPaperCases.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNaryBooleanPolyDataFilter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <unistd.h>
#include <vector>

namespace vtkcsg
{
namespace
{
struct BooleanArguments
{
  std::string Expression;
  std::string Output;
  std::string Case;
  std::string Stats;
  std::vector<std::string> Inputs;
  int Threads = 0;
  int LeafSize = 20;
  bool Polygons = false;
  double Voxel = -1; // --volumetric: the voxel, 0 automatic; -1 the exact kernel
};

void PrintUsage(std::ostream& os)
{
  std::string cases;
  for (const std::string& name : csg::PaperCaseNames())
  {
    cases += (cases.empty() ? "" : ", ") + name;
  }
  os << "usage: vtkcsg boolean -e EXPR -o OUT [options] IN...\n"
        "       vtkcsg boolean --case NAME [-o OUT] [options]\n"
        "\n"
        "Boolean function of N closed meshes in one pass (QuickCSG). Files are\n"
        ".ply .stl .obj .vtp or .off, chosen by extension. Prints the figures.\n"
        "\n"
        "  -e, --expression EXPR  function of the 0-based inputs, e.g. \"0 - 1\",\n"
        "                         \"union(0..24) - union(25..49)\", \"min2\", \"intersection\";\n"
        "                         with --case it replaces the case's own\n"
        "  -o, --output OUT       the result mesh\n"
        "  --case NAME            a QuickCSG paper case instead of IN...:\n"
        "                         "
     << cases
     << "\n"
        "  --threads N            worker threads (default 0: all)\n"
        "  --volumetric VOXEL     the boolean on OpenVDB level sets of that voxel (or\n"
        "                         'auto': the box's diagonal / 256), for inputs the exact\n"
        "                         kernel refuses (open, self-intersecting); approximate,\n"
        "                         with voxel_size and error_estimate in the figures\n"
        "  --leaf-size N          facets per brute-force KD leaf (default 20)\n"
        "  --polygons             keep convex output facets as polygons (STL gets triangles)\n"
        "  --stats FILE.json      write the figures as JSON\n"
        "  -h, --help             this text\n";
}

// Returns false when help was asked for.
bool ParseArguments(int argc, char* argv[], BooleanArguments& args)
{
  bool haveExpression = false;
  const bool parsed =
    CommandLine("boolean")
      .AddOption({ "-e", "--expression" },
        [&](const std::string&, const std::string& v) {
          args.Expression = v;
          haveExpression = true;
        })
      .AddOption(
        { "-o", "--output" }, [&](const std::string&, const std::string& v) { args.Output = v; })
      .AddOption({ "--case" }, [&](const std::string&, const std::string& v) { args.Case = v; })
      .AddOption({ "--stats" }, [&](const std::string&, const std::string& v) { args.Stats = v; })
      .AddOption({ "--threads" },
        [&](const std::string& o, const std::string& v) {
          args.Threads = static_cast<int>(ParseInteger(o, v, 0));
        })
      .AddOption({ "--leaf-size" },
        [&](const std::string& o, const std::string& v) {
          args.LeafSize = static_cast<int>(ParseInteger(o, v, 1));
        })
      .AddOption({ "--volumetric" },
        [&](const std::string& o, const std::string& v) {
          char* end = nullptr;
          args.Voxel = v == "auto" ? 0.0 : std::strtod(v.c_str(), &end);
          if (v != "auto" &&
            (end != v.c_str() + v.size() || !(args.Voxel > 0) || !std::isfinite(args.Voxel)))
          {
            throw UsageError(o + " takes a positive voxel size or 'auto', not '" + v + "'");
          }
        })
      .AddFlag({ "--polygons" }, [&] { args.Polygons = true; })
      .OnWord([&](const std::string& word) { args.Inputs.push_back(word); })
      .Parse(argc, argv);
  if (!parsed)
  {
    return false;
  }

  if (args.Case.empty() == args.Inputs.empty())
  {
    throw UsageError("give either input files or --case NAME (see vtkcsg boolean --help)");
  }
  if (args.Case.empty() && !haveExpression)
  {
    throw UsageError("-e EXPR is required with input files");
  }
  if (args.Case.empty() && args.Output.empty())
  {
    throw UsageError("-o OUT is required with input files");
  }
  if (!args.Output.empty() && !IsMeshFileName(args.Output))
  {
    throw UsageError("'" + args.Output + "': unknown extension (use .ply .stl .obj .vtp or .off)");
  }
  return true;
}

// A one-line bar redrawn in place; only on a terminal, so logs stay clean.
class ProgressBar
{
public:
  explicit ProgressBar(vtkAlgorithm* algorithm)
    : Enabled(isatty(STDERR_FILENO) != 0)
  {
    if (this->Enabled)
    {
      this->Callback->SetClientData(this);
      this->Callback->SetCallback(&ProgressBar::OnProgress);
      algorithm->AddObserver(vtkCommand::ProgressEvent, this->Callback);
    }
  }
  ~ProgressBar()
  {
    if (this->Percent >= 0)
    {
      std::cerr << "\r" << std::string(Width + 16, ' ') << "\r" << std::flush;
    }
  }
  ProgressBar(const ProgressBar&) = delete;
  void operator=(const ProgressBar&) = delete;

private:
  static constexpr int Width = 40;

  static void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ProgressBar*>(clientData);
    const int percent = static_cast<int>(100.0 * *static_cast<double*>(callData));
    if (percent == self->Percent)
    {
      return;
    }
    self->Percent = percent;
    const int filled = percent * Width / 100;
    std::cerr << "\rboolean [" << std::string(filled, '#') << std::string(Width - filled, ' ')
              << "] " << std::setw(3) << percent << "%" << std::flush;
  }

  bool Enabled;
  int Percent = -1;
  vtkNew<vtkCallbackCommand> Callback;
};

nlohmann::json Figures(vtkPolyData* output, vtkPolyData* triangles, double seconds)
{
  auto count = [&](const char* name, int tuple = 0) {
    return static_cast<long long>(FieldValue(output, name, tuple));
  };
  // The enclosed volume by the divergence theorem over each polygon's fan: exact for any
  // closed oriented surface, whatever its polygons (the exact kernel keeps a polygon whole
  // where a tessellation would lose a fin of no area).
  double volume = 0;
  auto polygons = vtk::TakeSmartPointer(output->GetPolys()->NewIterator());
  for (polygons->GoToFirstCell(); !polygons->IsDoneWithTraversal(); polygons->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    polygons->GetCurrentCell(size, ids);
    double a[3], b[3], c[3];
    output->GetPoint(ids[0], a);
    for (vtkIdType k = 1; k + 1 < size; ++k)
    {
      output->GetPoint(ids[k], b);
      output->GetPoint(ids[k + 1], c);
      volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                  a[2] * (b[0] * c[1] - b[1] * c[0])) /
        6;
    }
  }
  nlohmann::json figures;
  figures["time_s"] = seconds;
  figures["stages"] = { { "topology", FieldValue(output, "TopologySeconds") },
    { "kd_vertices", FieldValue(output, "KdVerticesSeconds") },
    { "facets", FieldValue(output, "FacetsSeconds") },
    { "kernel_total", FieldValue(output, "TotalSeconds") } };
  figures["input_facets"] = count("InputFacets");
  figures["output_triangles"] = static_cast<long long>(triangles->GetNumberOfPolys());
  figures["output_cells"] = static_cast<long long>(output->GetNumberOfPolys());
  figures["output_points"] = static_cast<long long>(output->GetNumberOfPoints());
  figures["errors"] = count("Errors");
  figures["volume"] = volume;
  figures["vertices_by_order"] = { count("VerticesByOrder", 0), count("VerticesByOrder", 1),
    count("VerticesByOrder", 2) };
  figures["looplets"] = count("Looplets");
  figures["predicates"] = { { "filtered", count("PredicatesFiltered") },
    { "exact", count("PredicatesExact") }, { "collapsed_facets", count("CollapsedFacets") },
    { "inverted_facets", count("InvertedFacets") } };
  figures["threads"] = count("Threads");
  figures["dropped_shells"] = count("DroppedShells");
  figures["split_shells"] = count("SplitShells");
  figures["snap_crossings"] = count("SnapCrossings");
  if (output->GetFieldData()->GetArray("VoxelSize"))
  {
    figures["voxel_size"] = FieldValue(output, "VoxelSize");
    figures["error_estimate"] = FieldValue(output, "ErrorEstimate");
  }
  figures["kd"] = { { "nodes", count("KdNodes") }, { "leaves", count("KdLeaves") },
    { "pruned", count("KdPrunedCells") }, { "copied", count("KdCopiedCells") },
    { "max_depth", count("KdMaxDepth") } };
  return figures;
}

void PrintFigures(const nlohmann::json& f, std::ostream& os)
{
  const nlohmann::json& s = f["stages"];
  const nlohmann::json& v = f["vertices_by_order"];
  const nlohmann::json& kd = f["kd"];
  os << std::setprecision(6);
  os << "input_facets       " << f["input_facets"] << "\n"
     << "time_s             " << f["time_s"].get<double>() << "\n"
     << "  topology         " << s["topology"].get<double>() << "\n"
     << "  kd_vertices      " << s["kd_vertices"].get<double>() << "\n"
     << "  facets           " << s["facets"].get<double>() << "\n"
     << "output_triangles   " << f["output_triangles"] << "\n"
     << "errors             " << f["errors"] << "\n"
     << "volume             " << std::setprecision(12) << f["volume"].get<double>() << "\n"
     << "vertices_by_order  " << v[0] << " " << v[1] << " " << v[2] << "\n"
     << "kd                 " << kd["nodes"] << " nodes, " << kd["leaves"] << " leaves, "
     << kd["pruned"] << " pruned, " << kd["copied"] << " copied, depth " << kd["max_depth"] << "\n"
     << "threads            " << f["threads"] << "\n";
  if (f["dropped_shells"].get<long long>() > 0)
  {
    os << "dropped_shells     " << f["dropped_shells"]
       << " (bounding nothing by the positive winding rule)\n";
  }
  if (f["split_shells"].get<long long>() > 0)
  {
    os << "split_shells       " << f["split_shells"]
       << " (inputs added: shells of an input that cross each other, their windings summed)\n";
  }
  if (f["snap_crossings"].get<long long>() > 0)
  {
    os << "snap_crossings     " << f["snap_crossings"]
       << " (facet pairs of one input within a grid step, crossing once snapped)\n";
  }
  if (f.contains("voxel_size"))
  {
    os << std::setprecision(6) << "voxel_size         " << f["voxel_size"].get<double>()
       << " (error_estimate " << f["error_estimate"].get<double>() << ")\n";
  }
  const nlohmann::json& p = f["predicates"];
  const long long decided = p["filtered"].get<long long>() + p["exact"].get<long long>();
  if (decided > 0)
  {
    os << "exact_fallbacks    " << p["exact"] << " of " << decided << " predicates ("
       << std::setprecision(3) << 100.0 * p["exact"].get<long long>() / decided << " %), "
       << p["collapsed_facets"] << " collapsed facets\n";
  }
  os << std::flush;
}
}

int RunBoolean(int argc, char* argv[])
{
  BooleanArguments args;
  if (!ParseArguments(argc, argv, args))
  {
    PrintUsage(std::cout);
    return 0;
  }
  MessageWindow* messages = MessageWindow::Install();

  vtkNew<vtkNaryBooleanPolyDataFilter> boolean;
  nlohmann::json stats;
  if (!args.Case.empty())
  {
    csg::PaperCase paperCase = csg::MakePaperCase(args.Case);
    if (paperCase.Inputs.empty())
    {
      std::string names;
      for (const std::string& name : csg::PaperCaseNames())
      {
        names += " " + name;
      }
      throw UsageError("unknown case '" + args.Case + "' (known:" + names + ")");
    }
    for (const csg::Mesh& mesh : paperCase.Inputs)
    {
      boolean->AddInputData(PolyDataFromMesh(mesh));
    }
    if (args.Expression.empty())
    {
      args.Expression = paperCase.Expression;
    }
    std::cout << "case               " << paperCase.Name << ": " << paperCase.Description << "\n";
    stats["case"] = paperCase.Name;
  }
  for (const std::string& path : args.Inputs)
  {
    boolean->AddInputData(ReadMesh(path, messages));
  }
  stats["inputs"] = boolean->GetNumberOfInputConnections(0);
  stats["expression"] = args.Expression;
  std::cout << "expression         " << args.Expression << "\n";

  boolean->SetExpression(args.Expression.c_str());
  boolean->SetNumberOfThreads(args.Threads);
  boolean->SetLeafSize(args.LeafSize);
  boolean->SetOutputTriangles(!args.Polygons);
  boolean->SetVolumetric(args.Voxel >= 0);
  boolean->SetVoxelSize(std::max(0.0, args.Voxel));

  std::chrono::duration<double> elapsed{};
  {
    ProgressBar bar(boolean);
    const auto start = std::chrono::steady_clock::now();
    boolean->Update();
    elapsed = std::chrono::steady_clock::now() - start;
  }
  try
  {
    messages->ThrowIfError("");
  }
  catch (const Error& error)
  {
    // Inputs the exact kernel refuses (open, self-intersecting, flattened by the grid) still
    // have an answer, an approximate one.
    const std::string message = error.what();
    if (args.Voxel < 0 && message.rfind("Expression", 0) != 0)
    {
      throw Error(message + " (--volumetric VOXEL|auto takes open and self-intersecting inputs)");
    }
    throw;
  }
  vtkPolyData* output = boolean->GetOutput();

  vtkSmartPointer<vtkPolyData> triangles = output;
  if (args.Polygons)
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(output);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    triangles = triangulate->GetOutput();
  }
  stats.update(Figures(output, triangles, elapsed.count()));
  messages->ThrowIfError("volume");
  PrintFigures(stats, std::cout);

  if (!args.Output.empty())
  {
    WriteMesh(output, args.Output, messages);
    std::cout << "wrote              " << args.Output << std::endl;
  }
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
