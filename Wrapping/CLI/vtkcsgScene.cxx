// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg scene`: writes one of the CSG tree layout paper's procedural scenes.
#include "vtkcsgCommands.h"
#include "vtkcsgMessages.h"
#include "vtkcsgSceneIO.h"

#include "vtkCSGTree.h"
#include "vtkCSGTreeSource.h"
#include "vtkNew.h"

#include <iostream>

namespace vtkcsg
{
namespace
{
struct SceneArguments
{
  std::string Name, Output;
  int Scene = vtkCSGTreeSource::CITY;
  int Size = 0;     // 0: from Variant
  int Variant = -1; // 0, 1, 2 for a, b, c
  vtkTypeUInt64 Seed = 1;
  double Time = 0;
};

void PrintUsage(std::ostream& os)
{
  os << "usage: vtkcsg scene city|cheese|satellites (--size N | --variant a|b|c)\n"
        "                    -o SCENE.csg.json [options]\n"
        "\n"
        "Writes a procedural scene of the CSG tree layout paper (Table 2). Prints its\n"
        "primitive and node counts.\n"
        "\n"
        "  --size N                city: primitive budget; cheese: holes; satellites:\n"
        "                          satellites (5 primitives each, plus the planet)\n"
        "  --variant a|b|c         the paper's configuration: city 3385 / 343589 / 987218,\n"
        "                          cheese 1000 / 8000 / 32000, satellites 17513 / 224013\n"
        "  --seed S                seed of the generator (default 1)\n"
        "  --time T                orbit time of the satellites (default 0)\n"
        "  -o, --output SCENE.csg.json\n"
        "  -h, --help              this text\n";
}

// Returns false when help was asked for.
bool ParseArguments(int argc, char* argv[], SceneArguments& args)
{
  const bool parsed = CommandLine("scene")
                        .AddOption({ "-o", "--output" },
                          [&](const std::string&, const std::string& v) { args.Output = v; })
                        .AddOption({ "--size" },
                          [&](const std::string& o, const std::string& v) {
                            args.Size = static_cast<int>(ParseInteger(o, v, 1));
                          })
                        .AddOption({ "--variant" },
                          [&](const std::string&, const std::string& variant) {
                            if (variant != "a" && variant != "b" && variant != "c")
                            {
                              throw UsageError("--variant needs a, b or c, not '" + variant + "'");
                            }
                            args.Variant = variant[0] - 'a';
                          })
                        .AddOption({ "--seed" },
                          [&](const std::string& o, const std::string& v) {
                            args.Seed = static_cast<vtkTypeUInt64>(ParseInteger(o, v, 0));
                          })
                        .AddOption({ "--time" },
                          [&](const std::string& o, const std::string& v) {
                            args.Time = ParseNumbers(o, v, 1, ',')[0];
                          })
                        .OnWord(CommandLine::One(args.Name, "scene"))
                        .Parse(argc, argv);
  if (!parsed)
  {
    return false;
  }
  if (args.Name == "city")
  {
    args.Scene = vtkCSGTreeSource::CITY;
  }
  else if (args.Name == "cheese")
  {
    args.Scene = vtkCSGTreeSource::CHEESE;
  }
  else if (args.Name == "satellites")
  {
    args.Scene = vtkCSGTreeSource::SATELLITES;
  }
  else
  {
    throw UsageError(args.Name.empty()
        ? "give a scene: city, cheese or satellites"
        : "unknown scene '" + args.Name + "' (city, cheese, satellites)");
  }
  if ((args.Size > 0) == (args.Variant >= 0))
  {
    throw UsageError("give either --size N or --variant a|b|c");
  }
  if (args.Output.empty())
  {
    throw UsageError("-o SCENE.csg.json is required");
  }
  return true;
}
}

int RunScene(int argc, char* argv[])
{
  SceneArguments args;
  if (!ParseArguments(argc, argv, args))
  {
    PrintUsage(std::cout);
    return 0;
  }
  MessageWindow* messages = MessageWindow::Install();
  vtkNew<vtkCSGTreeSource> source;
  source->SetScene(args.Scene);
  source->SetSize(
    args.Size > 0 ? args.Size : vtkCSGTreeSource::GetPaperSize(args.Scene, args.Variant));
  source->SetSeed(args.Seed);
  source->SetTime(args.Time);
  source->Update();
  messages->ThrowIfError("");
  vtkCSGTree* tree = source->GetOutput();
  std::cout << "scene       " << args.Name << ", size " << source->GetSize() << ", seed "
            << args.Seed << "\n"
            << "primitives  " << tree->GetNumberOfPrimitives() << "\n"
            << "nodes       " << tree->GetNumberOfNodes() << " (height " << tree->GetHeight()
            << ")\n";
  WriteScene(tree, args.Output, messages);
  std::cout << "wrote       " << args.Output << std::endl;
  return 0;
}
}
