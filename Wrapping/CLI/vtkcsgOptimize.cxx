// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg optimize`: the paper's tree optimizer on a scene file.
#include "vtkcsgCommands.h"
#include "vtkcsgMessages.h"
#include "vtkcsgSceneIO.h"

#include "vtkCSGTree.h"
#include "vtkCSGTreeOptimizer.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"

#include <iomanip>
#include <iostream>

namespace vtkcsg
{
namespace
{
struct OptimizeArguments
{
  std::string Input, Output, Stats;
  bool PositiveForm = true, SpatialOptimization = true, HeightMinimization = true;
};

void PrintUsage(std::ostream& os)
{
  os << "usage: vtkcsg optimize SCENE -o OUT.csg.json [options]\n"
        "\n"
        "Restructures a CSG tree for fast ray traversal (positive form, SAH treelets,\n"
        "height minimisation, back to general form); point membership is unchanged.\n"
        "SCENE is a .csg.json, an OpenSCAD .csg or a .scad file. Prints the figures.\n"
        "\n"
        "  -o, --output OUT.csg.json  the optimized scene\n"
        "  --stats FILE.json          write the figures as JSON\n"
        "  --no-positive-form         skip phases (a) and (d)\n"
        "  --no-spatial               skip phase (b), the SAH treelets\n"
        "  --no-height                skip phase (c), height minimisation\n"
        "  -h, --help                 this text\n";
}

// Returns false when help was asked for.
bool ParseArguments(int argc, char* argv[], OptimizeArguments& args)
{
  const bool parsed =
    CommandLine("optimize")
      .AddOption(
        { "-o", "--output" }, [&](const std::string&, const std::string& v) { args.Output = v; })
      .AddOption({ "--stats" }, [&](const std::string&, const std::string& v) { args.Stats = v; })
      .AddFlag({ "--no-positive-form" }, [&] { args.PositiveForm = false; })
      .AddFlag({ "--no-spatial" }, [&] { args.SpatialOptimization = false; })
      .AddFlag({ "--no-height" }, [&] { args.HeightMinimization = false; })
      .OnWord(CommandLine::One(args.Input, "SCENE"))
      .Parse(argc, argv);
  if (!parsed)
  {
    return false;
  }
  if (args.Input.empty())
  {
    throw UsageError("give a SCENE (see vtkcsg optimize --help)");
  }
  if (args.Output.empty())
  {
    throw UsageError("-o OUT.csg.json is required");
  }
  return true;
}

}

int RunOptimize(int argc, char* argv[])
{
  OptimizeArguments args;
  if (!ParseArguments(argc, argv, args))
  {
    PrintUsage(std::cout);
    return 0;
  }
  MessageWindow* messages = MessageWindow::Install();
  vtkSmartPointer<vtkCSGTree> input = ReadScene(args.Input, messages);

  vtkNew<vtkCSGTreeOptimizer> optimizer;
  optimizer->SetInputData(input);
  optimizer->SetPositiveForm(args.PositiveForm);
  optimizer->SetSpatialOptimization(args.SpatialOptimization);
  optimizer->SetHeightMinimization(args.HeightMinimization);
  optimizer->Update();
  messages->ThrowIfError("");
  vtkCSGTree* output = optimizer->GetOutput();

  auto count = [&](const char* name) { return static_cast<long long>(FieldValue(output, name)); };
  nlohmann::json stats;
  stats["input"] = args.Input;
  stats["primitives"] = static_cast<long long>(output->GetNumberOfPrimitives());
  stats["nodes_before"] = count("NodesBefore");
  stats["nodes_after"] = count("NodesAfter");
  stats["height_before"] = count("HeightBefore");
  stats["height_after"] = count("HeightAfter");
  stats["sah_before"] = FieldValue(output, "SAHBefore");
  stats["sah_after"] = FieldValue(output, "SAHAfter");
  stats["duplicated_leaves"] = count("DuplicatedLeaves");
  stats["rotations"] = count("Rotations");
  stats["distributions"] = count("Distributions");
  stats["time_s"] = FieldValue(output, "Seconds");
  std::cout << std::setprecision(6) << "primitives         " << stats["primitives"] << "\n"
            << "nodes              " << stats["nodes_before"] << " -> " << stats["nodes_after"]
            << "\n"
            << "height             " << stats["height_before"] << " -> " << stats["height_after"]
            << "\n"
            << "sah                " << stats["sah_before"].get<double>() << " -> "
            << stats["sah_after"].get<double>() << "\n"
            << "duplicated_leaves  " << stats["duplicated_leaves"] << "\n"
            << "time_s             " << stats["time_s"].get<double>() << "\n";

  WriteScene(output, args.Output, messages);
  std::cout << "wrote              " << args.Output << std::endl;
  if (!args.Stats.empty())
  {
    WriteStats(stats, args.Stats);
  }
  return 0;
}
}
