// SPDX-License-Identifier: BSD-3-Clause
// A two-part mould around a scanned object: the scan's points and normals become a closed
// solid (vtkCSGSurfaceReconstruction: PCL Poisson, cleaned by CGAL), and a block minus that
// solid, cut in two, comes from the exact n-ary boolean. The halves are written as STL and
// drawn opened side by side:
//
//   MouldExample ../shared/data/meshes/common-3d-test-models/stanford-bunny.obj bunny
//
// The Stanford bunny's scan is open (holes in its base), which the exact boolean refuses;
// its vertices and normals are the scan here. Writes PREFIX-solid.stl, PREFIX-lower.stl,
// PREFIX-upper.stl and PREFIX.png; exits 1 unless the halves and the solid fill the block.
#include "vtkActor.h"
#include "vtkCSGSurfaceReconstruction.h"
#include "vtkCamera.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkMassProperties.h"
#include "vtkNaryBooleanPolyDataFilter.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSTLWriter.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace
{
double Volume(vtkAlgorithm* source)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(source->GetOutputPort());
  mass->Update();
  return mass->GetVolume();
}

void Write(vtkAlgorithm* source, const std::string& path)
{
  vtkNew<vtkSTLWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
}

// A half turned by `turn` degrees about the z axis through `centre`, then moved along x.
void AddHalf(
  vtkRenderer* renderer, vtkAlgorithm* half, const double centre[3], double turn, double shift)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(half->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetOrigin(centre);
  actor->RotateZ(turn);
  actor->AddPosition(shift, 0, 0);
  actor->GetProperty()->SetColor(0.85, 0.62, 0.42);
  renderer->AddActor(actor);
}
}

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: " << argv[0] << " SCAN.obj PREFIX" << std::endl;
    return 2;
  }
  const std::string prefix = argv[2];
  vtkNew<vtkOBJReader> scan;
  scan->SetFileName(argv[1]);
  // The scan's points with normals from its triangles, as a scanner with normals gives them.
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(scan->GetOutputPort());
  normals->SplittingOff();
  normals->ComputeCellNormalsOff();

  vtkNew<vtkCSGSurfaceReconstruction> solid;
  solid->SetInputConnection(normals->GetOutputPort());
  solid->SetDepth(8);
  solid->Update();
  if (solid->GetOutput()->GetNumberOfPolys() == 0)
  {
    return 1; // vtkCSGSurfaceReconstruction has said why
  }

  // The block: the solid's box with a margin; the parting plane through its middle in y.
  double b[6];
  solid->GetOutput()->GetBounds(b);
  const double margin = 0.15 * std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  const double middle = 0.5 * (b[2] + b[3]);
  vtkNew<vtkCubeSource> blockFaces, belowFaces;
  blockFaces->SetBounds(
    b[0] - margin, b[1] + margin, b[2] - margin, b[3] + margin, b[4] - margin, b[5] + margin);
  belowFaces->SetBounds(b[0] - 2 * margin, b[1] + 2 * margin, b[2] - 2 * margin, middle,
    b[4] - 2 * margin, b[5] + 2 * margin); // everything under the parting plane
  blockFaces->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  belowFaces->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  // vtkCubeSource gives each face its own corners; the boolean takes closed meshes.
  vtkNew<vtkCleanPolyData> block, below;
  block->SetInputConnection(blockFaces->GetOutputPort());
  below->SetInputConnection(belowFaces->GetOutputPort());

  // Inputs: 0 the block, 1 the solid, 2 below the parting plane.
  vtkNew<vtkNaryBooleanPolyDataFilter> lower, upper;
  lower->SetExpression("(0 & 2) - 1");
  upper->SetExpression("0 - 1 - 2");
  for (vtkNaryBooleanPolyDataFilter* half : { lower.Get(), upper.Get() })
  {
    half->AddInputConnection(block->GetOutputPort());
    half->AddInputConnection(solid->GetOutputPort());
    half->AddInputConnection(below->GetOutputPort());
    half->Update();
    if (half->GetOutput()->GetNumberOfPolys() == 0)
    {
      return 1; // the boolean has said why
    }
  }

  const double blockVolume =
    (b[1] - b[0] + 2 * margin) * (b[3] - b[2] + 2 * margin) * (b[5] - b[4] + 2 * margin);
  const double solidVolume = Volume(solid);
  const double lowerVolume = Volume(lower), upperVolume = Volume(upper);
  const double gap = std::abs(lowerVolume + upperVolume + solidVolume - blockVolume) / blockVolume;
  std::cout << "solid: " << solid->GetOutput()->GetNumberOfPolys() << " triangles, volume "
            << solidVolume << "; halves " << lowerVolume << " + " << upperVolume
            << " of the block's " << blockVolume << " (relative gap " << gap << ")" << std::endl;
  Write(solid, prefix + "-solid.stl");
  Write(lower, prefix + "-lower.stl");
  Write(upper, prefix + "-upper.stl");

  // The mould opened: the upper half turned over beside the lower, both cavities in view.
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  const double centre[3] = { 0.5 * (b[0] + b[1]), middle, 0.5 * (b[4] + b[5]) };
  AddHalf(renderer, lower, centre, 0, 0);
  AddHalf(renderer, upper, centre, 180, (b[1] - b[0]) + 3 * margin);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetViewUp(0, 0, -1);
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1] + 1, centre[2] + 0.8);
  renderer->ResetCamera();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(480, 320);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> image;
  image->SetInput(window);
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(image->GetOutputPort());
  png->SetFileName((prefix + ".png").c_str());
  png->Write();
  // The exact boolean's pieces (closed: it checks every result) fill the block to the rounding
  // of the inputs to its grid; a lost or doubled piece would not.
  return gap < 1e-9 ? 0 : 1;
}
