// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVisualHull.h"

#include "vtkCSGDataConversion.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "vtkVisualHullConversion.h"

#include "csgCamera.h"
#include "csgSilhouette.h"
#include "csgVisualHull.h"

#include <chrono>

vtkStandardNewMacro(vtkVisualHull);

namespace
{
// Share of the progress bar given to reading the silhouettes; the boolean has the rest.
constexpr double SilhouetteProgress = 0.2;

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}

//------------------------------------------------------------------------------
vtkVisualHull::vtkVisualHull()
  : NumberOfThreads(0)
  , OutputTriangles(true)
{
}

vtkVisualHull::~vtkVisualHull() = default;

//------------------------------------------------------------------------------
int vtkVisualHull::FillInputPortInformation(int port, vtkInformation* info)
{
  if (!this->Superclass::FillInputPortInformation(port, info))
  {
    return 0;
  }
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // the files are the other way in
  return 1;
}

//------------------------------------------------------------------------------
// Errors leave the output empty and return 1, as vtkNaryBooleanPolyDataFilter does.
int vtkVisualHull::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const auto start = std::chrono::steady_clock::now();
  const int numberOfCones = inputVector[0]->GetNumberOfInformationObjects();
  const double booleanStart = numberOfCones > 0 ? 0.0 : SilhouetteProgress;
  csg::NaryBooleanOptions booleanOptions;
  booleanOptions.NumberOfThreads = this->NumberOfThreads;
  booleanOptions.OutputTriangles = this->OutputTriangles;
  // The kernel calls this from the calling thread only, so observers run where they expect.
  booleanOptions.Progress = [this, booleanStart](double fraction) {
    this->UpdateProgress(booleanStart + (1 - booleanStart) * fraction);
    return !this->GetAbortExecute();
  };
  this->UpdateProgress(0.0);

  csg::VisualHullResult result;
  double silhouetteSeconds = 0;
  std::string error;
  if (numberOfCones > 0)
  {
    std::vector<csg::Mesh> cones(numberOfCones);
    for (int i = 0; i < numberOfCones; ++i)
    {
      if (!vtkVisualHullConversion::PolyDataToMesh(
            vtkPolyData::GetData(inputVector[0], i), cones[i], &error))
      {
        vtkErrorMacro("Cone " << i << " " << error << ".");
        return 1;
      }
    }
    result = csg::IntersectCones(cones, booleanOptions);
  }
  else
  {
    if (this->CameraFileName.empty())
    {
      vtkErrorMacro("No input: connect cones, or set CameraFileName.");
      return 1;
    }
    std::vector<csg::Camera> cameras;
    if (!csg::ReadCameraFile(this->CameraFileName, cameras, &error))
    {
      vtkErrorMacro(<< error);
      return 1;
    }
    const std::string directory = this->ImageDirectory.empty()
      ? vtkVisualHullConversion::DirectoryOf(this->CameraFileName)
      : this->ImageDirectory + "/";
    const csg::SilhouetteOptions options = vtkVisualHullConversion::SilhouetteOptionsOf(this);
    std::vector<csg::Silhouette> silhouettes(cameras.size());
    for (size_t i = 0; i < cameras.size(); ++i)
    {
      const csg::Camera& camera = cameras[i];
      if (!csg::ReadSilhouette(directory + camera.Image, "", options, silhouettes[i], &error))
      {
        vtkErrorMacro("View " << i << ": " << error);
        return 1;
      }
      if (camera.Width > 0 &&
        (camera.Width != silhouettes[i].Width || camera.Height != silhouettes[i].Height))
      {
        vtkErrorMacro("View " << i << ": " << camera.Image << " is " << silhouettes[i].Width << "x"
                              << silhouettes[i].Height << ", the camera's " << camera.Width << "x"
                              << camera.Height << ".");
        return 1;
      }
      this->UpdateProgress(SilhouetteProgress * (i + 1) / cameras.size());
      if (this->GetAbortExecute())
      {
        return 1;
      }
    }
    silhouetteSeconds = SecondsSince(start);

    csg::VisualHullOptions options3d;
    options3d.NearDepth = this->NearDepth;
    options3d.FarDepth = this->FarDepth;
    options3d.UseBoundingBox = this->UseBoundingBox;
    for (int a = 0; a < 3; ++a)
    {
      options3d.BoxMin[a] = this->Bounds[2 * a];
      options3d.BoxMax[a] = this->Bounds[2 * a + 1];
    }
    options3d.Boolean = booleanOptions;
    result = csg::ComputeVisualHull(cameras, silhouettes, options3d);
  }
  if (!vtkCSGDataConversion::KernelSucceeded(this, result.Ok, result.ErrorMessage))
  {
    return 1;
  }

  vtkCSGDataConversion::SetPolygons(
    result.Hull.Points, result.Hull.FacetOffsets, result.Hull.FacetVertices, output);
  // Which view carved each facet (the box's facets: the number of views).
  vtkCSGDataConversion::AddCellArray<vtkIntArray>(
    output->GetCellData(), "ConeIndex", result.ConeIndex);
  using vtkCSGDataConversion::AddFieldArray;
  const csg::VisualHullStatistics& s = result.Statistics;
  vtkFieldData* fieldData = output->GetFieldData();
  AddFieldArray<vtkIdTypeArray>(fieldData, "Cones", { s.Cones });
  AddFieldArray<vtkIdTypeArray>(fieldData, "ConeFacets", { s.ConeFacets });
  AddFieldArray<vtkDoubleArray>(fieldData, "SilhouetteSeconds", { silhouetteSeconds });
  AddFieldArray<vtkDoubleArray>(fieldData, "ConeSeconds", { s.ConeSeconds });
  AddFieldArray<vtkDoubleArray>(fieldData, "BooleanSeconds", { s.BooleanSeconds });
  AddFieldArray<vtkDoubleArray>(fieldData, "TopologySeconds", { s.Boolean.TopologySeconds });
  AddFieldArray<vtkDoubleArray>(fieldData, "KdVerticesSeconds", { s.Boolean.KdVerticesSeconds });
  AddFieldArray<vtkDoubleArray>(fieldData, "FacetsSeconds", { s.Boolean.FacetsSeconds });
  AddFieldArray<vtkDoubleArray>(fieldData, "TotalSeconds", { SecondsSince(start) });
  AddFieldArray<vtkIdTypeArray>(fieldData, "Errors", { s.Boolean.Errors });
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkVisualHull::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageDirectory: " << this->ImageDirectory << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "OutputTriangles: " << (this->OutputTriangles ? "On" : "Off") << "\n";
}
