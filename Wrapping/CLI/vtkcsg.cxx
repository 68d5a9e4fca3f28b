// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg <command> ...`: loads the command's module (vtkcsg-<command>.so, in
// VTKCSG_COMMAND_PATH from this executable's directory) and runs it.
#include <dlfcn.h>
#include <limits.h>
#include <unistd.h>

#include <cstring>
#include <iostream>
#include <string>

namespace
{
struct Command
{
  const char* Name;
  const char* Summary;
};

const Command Commands[] = {
  { "boolean", "n-ary boolean of closed meshes or of a QuickCSG paper case" },
  { "scene", "write a procedural scene of the CSG tree layout paper" },
  { "optimize", "restructure a CSG tree for fast ray traversal" },
  { "render", "ray trace a CSG scene into an image and buffers" },
  { "view", "a CSG scene in an interactive window" },
  { "visualhull", "visual hull of calibrated silhouette images" },
  { "views", "write synthetic silhouettes and cameras of a mesh" },
  { "mesh", "the exact boundary mesh of a CSG scene" },
  { "crop", "the points of a cloud inside a CSG scene or a closed mesh" },
  { "surface", "a closed solid from a scanned point cloud" },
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

/** The path of a command's module, or "" where this executable's own path is unknown. */
std::string ModulePath(const std::string& name)
{
  char self[PATH_MAX];
  const ssize_t length = readlink("/proc/self/exe", self, sizeof self - 1);
  if (length <= 0)
  {
    return std::string();
  }
  const std::string executable(self, static_cast<size_t>(length));
  return executable.substr(0, executable.rfind('/') + 1) + VTKCSG_COMMAND_PATH + "/vtkcsg-" + name +
    ".so";
}

int Run(const std::string& name, int argc, char* argv[])
{
  const std::string path = ModulePath(name);
  // RTLD_NOW: a module that cannot resolve a symbol fails here, in one line.
  void* module = path.empty() ? nullptr : dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  using Entry = int (*)(int, char*[]);
  Entry run = module ? reinterpret_cast<Entry>(dlsym(module, "vtkcsgRunCommand")) : nullptr;
  if (!run)
  {
    std::cerr << "vtkcsg " << name << ": error: cannot load the command's module: "
              << (path.empty() ? "this executable's path is unknown" : dlerror()) << std::endl;
    return 1;
  }
  return run(argc, argv);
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
      return Run(command.Name, argc - 1, argv + 1);
    }
  }
  std::cerr << "vtkcsg: unknown command '" << argv[1] << "' (see vtkcsg --help)" << std::endl;
  return 2;
}
