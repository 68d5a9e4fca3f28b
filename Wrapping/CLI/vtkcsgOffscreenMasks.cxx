// SPDX-License-Identifier: BSD-3-Clause
#include "vtkcsgOffscreenMasks.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdio>

namespace vtkcsg
{
bool RenderMasksOffscreen(const csg::Mesh& mesh, std::vector<csg::Camera>& cameras,
  const std::string& folder, std::string* error)
{
  vtkNew<vtkPolyData> polyData;
  vtkNew<vtkPoints> points;
  for (int64_t i = 0; i < mesh.GetNumberOfPoints(); ++i)
  {
    points->InsertNextPoint(&mesh.Points[3 * i]);
  }
  vtkNew<vtkCellArray> polys;
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(mesh.FacetOffsets[f + 1] - mesh.FacetOffsets[f]));
    for (int64_t k = mesh.FacetOffsets[f]; k < mesh.FacetOffsets[f + 1]; ++k)
    {
      polys->InsertCellPoint(static_cast<vtkIdType>(mesh.FacetVertices[k]));
    }
  }
  polyData->SetPoints(points);
  polyData->SetPolys(polys);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(polyData);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff(); // flat white: the mask is the coverage
  actor->GetProperty()->SetColor(1, 1, 1);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);

  for (size_t i = 0; i < cameras.size(); ++i)
  {
    csg::Camera& c = cameras[i];
    const int w = c.Width, h = c.Height;
    window->SetSize(w, h);
    const csg::Vec3 center = c.Center();
    const csg::Vec3 axis(c.R[6], c.R[7], c.R[8]), down(c.R[3], c.R[4], c.R[5]);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(center.x, center.y, center.z);
    camera->SetFocalPoint(center.x + axis.x, center.y + axis.y, center.z + axis.z);
    camera->SetViewUp(-down.x, -down.y, -down.z);
    camera->SetViewAngle(2 * std::atan(0.5 * h / c.K[4]) * 180 / 3.14159265358979323846);
    // Pixel (u, v) has its centre at (u, v), v downwards; VTK's viewport runs -1..1 upwards.
    camera->SetWindowCenter(2 * (c.K[2] + 0.5) / w - 1, 1 - 2 * (c.K[5] + 0.5) / h);
    renderer->ResetCameraClippingRange();
    window->Render();

    // The window's image and vtkImageData both run bottom-up; the PNG writer puts the top first.
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkUnsignedCharArray* pixels =
      vtkArrayDownCast<vtkUnsignedCharArray>(grab->GetOutput()->GetPointData()->GetScalars());
    vtkNew<vtkImageData> mask;
    mask->SetDimensions(w, h, 1);
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* out = static_cast<unsigned char*>(mask->GetScalarPointer());
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        out[y * w + x] = pixels->GetValue(3 * (y * w + x)) > 127 ? 255 : 0;
      }
    }
    char name[32];
    std::snprintf(name, sizeof(name), "view%03zu.png", i);
    c.Image = name;
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(mask);
    writer->SetFileName((folder + "/" + name).c_str());
    writer->Write();
    if (writer->GetErrorCode() != 0)
    {
      *error = folder + "/" + name + ": cannot write";
      return false;
    }
  }
  return csg::WriteCamerasJSONFile(folder + "/cameras.json", cameras, error);
}
}
