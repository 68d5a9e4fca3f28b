// SPDX-License-Identifier: BSD-3-Clause
// Every point-cloud-reading path of vtkcsg (.pcd .vtp .xyz .ply; the first byte chooses): any file
// is read or refused with one message naming it; a small cloud read is classified against a
// box and what is kept written back as .pcd and read again, the same number of points.
#include "csgFuzzCheck.h"
#include "vtkcsgCloudIO.h"
#include "vtkcsgCommands.h"
#include "vtkcsgMessages.h"

#include "vtkCSGPointClassifier.h"
#include "vtkCSGTree.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include "csgScene.h"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <unistd.h>

namespace
{
// Larger clouds are read but not classified: the membership kernel has its own tests.
constexpr vtkIdType ClassifiedPoints = 256;

vtkSmartPointer<vtkCSGTree> Box()
{
  csg::Scene scene;
  scene.Root =
    scene.AddLeaf(scene.AddPrimitive(csg::MakeBox(csg::Vec3(0, 0, 0), csg::Vec3(1, 1, 1))));
  scene.Finalize();
  auto tree = vtkSmartPointer<vtkCSGTree>::New();
  tree->SetScene(std::move(scene));
  return tree;
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const char* const extensions[] = { "pcd", "vtp", "xyz", "ply" };
  static vtkcsg::MessageWindow* messages = vtkcsg::MessageWindow::Install();
  static vtkSmartPointer<vtkCSGTree> box = Box();
  if (size == 0)
  {
    return 0;
  }
  const std::string stem = "csgFuzzCloudFile-" + std::to_string(getpid());
  const std::string path = stem + "." + extensions[data[0] % std::size(extensions)];
  const std::string kept = stem + "-kept.pcd";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data) + 1, size - 1);
  try
  {
    vtkSmartPointer<vtkPolyData> cloud = vtkcsg::ReadCloud(path, messages);
    if (cloud->GetNumberOfPoints() <= ClassifiedPoints)
    {
      vtkNew<vtkCSGPointClassifier> classifier;
      classifier->SetInputData(cloud);
      classifier->SetSolidData(box);
      classifier->SetNumberOfThreads(1);
      classifier->Update();
      messages->ThrowIfError(path);
      vtkPolyData* inside = classifier->GetOutput();
      if (inside->GetNumberOfPoints() > 0)
      {
        vtkcsg::WriteCloud(inside, kept, messages);
        csgfuzz::Require(
          vtkcsg::ReadCloud(kept, messages)->GetNumberOfPoints() == inside->GetNumberOfPoints(),
          "the points kept read back as written");
      }
    }
  }
  catch (const vtkcsg::Error& error)
  {
    csgfuzz::Require(std::string(error.what()).find(path) != std::string::npos,
      std::string("a refusal names the file: ") + error.what());
  }
  std::remove(path.c_str());
  std::remove(kept.c_str());
  return 0;
}
