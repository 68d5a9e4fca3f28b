// SPDX-License-Identifier: BSD-3-Clause
// Every mesh-reading path of vtkcsg (.ply .stl .obj .off .vtp; the first byte chooses): any
// file is read or refused with one message naming it; a small mesh read goes on through the
// boolean filter's conversion, which checks its indices and coordinates.
#include "csgFuzzCheck.h"
#include "vtkcsgCommands.h"
#include "vtkcsgMeshIO.h"
#include "vtkcsgMessages.h"

#include "vtkNaryBooleanPolyDataFilter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <unistd.h>

namespace
{
// Larger meshes are read but not converted: the kernel's own fuzz target covers it.
constexpr vtkIdType ConvertedCells = 256;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const char* const extensions[] = { "ply", "stl", "obj", "off", "vtp" };
  static vtkcsg::MessageWindow* messages = vtkcsg::MessageWindow::Install();
  if (size == 0)
  {
    return 0;
  }
  const std::string path = "csgFuzzMeshFile-" + std::to_string(getpid()) + "." +
    extensions[data[0] % std::size(extensions)];
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data) + 1, size - 1);
  try
  {
    vtkSmartPointer<vtkPolyData> mesh = vtkcsg::ReadMesh(path, messages);
    if (mesh->GetNumberOfCells() <= ConvertedCells)
    {
      vtkNew<vtkNaryBooleanPolyDataFilter> boolean;
      boolean->SetExpression("0");
      boolean->SetNumberOfThreads(1);
      boolean->AddInputData(mesh);
      boolean->Update();
      messages->ThrowIfError(path);
    }
  }
  catch (const vtkcsg::Error& error)
  {
    csgfuzz::Require(std::string(error.what()).find(path) != std::string::npos,
      std::string("a refusal names the file: ") + error.what());
  }
  std::remove(path.c_str());
  return 0;
}
