// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg <command> ...`: dispatches to one subcommand per source file.
#include "vtkcsgCommands.h"

#include <cstring>
#include <iostream>

namespace
{
struct Command
{
  const char* Name;
  const char* Summary;
  int (*Run)(int argc, char* argv[]);
};

const Command Commands[] = {
  { "boolean", "n-ary boolean of closed meshes or of a QuickCSG paper case", vtkcsg::RunBoolean },
  { "scene", "write a procedural scene of the CSG tree layout paper", vtkcsg::RunScene },
  { "optimize", "restructure a CSG tree for fast ray traversal", vtkcsg::RunOptimize },
  { "render", "ray trace a CSG scene into an image and buffers", vtkcsg::RunRender },
  { "view", "a CSG scene in an interactive window", vtkcsg::RunView },
  { "visualhull", "visual hull of calibrated silhouette images", vtkcsg::RunVisualHull },
  { "views", "write synthetic silhouettes and cameras of a mesh", vtkcsg::RunViews },
  { "mesh", "the exact boundary mesh of a CSG scene", vtkcsg::RunMesh },
  { "crop", "the points of a cloud inside a CSG scene or a closed mesh", vtkcsg::RunCrop },
  { "surface", "a closed solid from a scanned point cloud", vtkcsg::RunSurface },
};

void PrintUsage(std::ostream& os)
{
  os << "usage: vtkcsg <command> [options]\n\ncommands:\n";
  for (const Command& command : Commands)
  {
    os << "  " << command.Name << std::string(12 - std::strlen(command.Name), ' ')
       << command.Summary << "\n";
  }
  os << "\n'vtkcsg <command> --help' describes a command's options.\n";
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    PrintUsage(std::cerr);
    return 2;
  }
  if (!std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help"))
  {
    PrintUsage(std::cout);
    return 0;
  }
  for (const Command& command : Commands)
  {
    if (!std::strcmp(argv[1], command.Name))
    {
      try
      {
        return command.Run(argc - 1, argv + 1);
      }
      catch (const vtkcsg::Error& error)
      {
        std::cerr << "vtkcsg " << command.Name << ": error: " << error.what() << std::endl;
        return error.ExitCode;
      }
      catch (const std::exception& error)
      {
        std::cerr << "vtkcsg " << command.Name << ": error: " << error.what() << std::endl;
        return 1;
      }
    }
  }
  std::cerr << "vtkcsg: unknown command '" << argv[1] << "' (see vtkcsg --help)" << std::endl;
  return 2;
}
