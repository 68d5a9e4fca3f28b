// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSilhouetteConeSource.h"

#include "vtkCSGDataConversion.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "vtkVisualHullConversion.h"

#include "csgCamera.h"
#include "csgSilhouette.h"
#include "csgSilhouetteCone.h"

#include <algorithm>
#include <array>

vtkStandardNewMacro(vtkSilhouetteConeSource);

//------------------------------------------------------------------------------
vtkSilhouetteConeSource::vtkSilhouetteConeSource()
  : CameraIndex(0)
  , Intrinsics{ 1, 0, 0, 0, 1, 0, 0, 0, 1 }
  , Rotation{ 1, 0, 0, 0, 1, 0, 0, 0, 1 }
  , Translation{ 0, 0, 0 }
{
}

vtkSilhouetteConeSource::~vtkSilhouetteConeSource() = default;

//------------------------------------------------------------------------------
bool vtkSilhouetteConeSource::SetProjectionMatrix(const double projection[12])
{
  std::array<double, 12> p;
  std::copy(projection, projection + 12, p.begin());
  csg::Camera camera;
  std::string error;
  if (!csg::CameraFromProjectionMatrix(p, camera, &error))
  {
    vtkErrorMacro("SetProjectionMatrix: " << error << ".");
    return false;
  }
  this->SetIntrinsics(camera.K.data());
  this->SetRotation(camera.R.data());
  this->SetTranslation(camera.T.data());
  return true;
}

//------------------------------------------------------------------------------
int vtkSilhouetteConeSource::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
// Errors leave the output empty and return 1, as vtkNaryBooleanPolyDataFilter does: a 0
// would add the executive's own, uninformative error.
int vtkSilhouetteConeSource::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  std::string error;

  csg::Camera camera;
  if (!this->CameraFileName.empty())
  {
    std::vector<csg::Camera> cameras;
    if (!csg::ReadCameraFile(this->CameraFileName, cameras, &error))
    {
      vtkErrorMacro(<< error);
      return 1;
    }
    if (this->CameraIndex >= static_cast<int>(cameras.size()))
    {
      vtkErrorMacro(<< this->CameraFileName << ": no camera " << this->CameraIndex << " (it has "
                    << cameras.size() << ")");
      return 1;
    }
    camera = cameras[this->CameraIndex];
  }
  else
  {
    std::copy(this->Intrinsics, this->Intrinsics + 9, camera.K.begin());
    std::copy(this->Rotation, this->Rotation + 9, camera.R.begin());
    std::copy(this->Translation, this->Translation + 3, camera.T.begin());
  }

  const csg::SilhouetteOptions options = vtkVisualHullConversion::SilhouetteOptionsOf(this);
  csg::Silhouette silhouette;
  vtkImageData* image =
    this->GetNumberOfInputConnections(0) > 0 ? vtkImageData::GetData(inputVector[0]) : nullptr;
  this->UpdateProgress(0.0);
  if (image)
  {
    cv::Mat mat;
    if (!vtkVisualHullConversion::ImageToMat(image, mat, &error) ||
      !csg::ExtractSilhouette(
        csg::SilhouetteMask(mat, cv::Mat(), options), options, silhouette, &error))
    {
      vtkErrorMacro("Input image: " << error);
      return 1;
    }
  }
  else
  {
    std::string path = this->FileName;
    if (path.empty() && !this->CameraFileName.empty() && !camera.Image.empty())
    {
      path = vtkVisualHullConversion::DirectoryOf(this->CameraFileName) + camera.Image;
    }
    if (path.empty())
    {
      vtkErrorMacro("No image: connect one, or set FileName or a CameraFileName naming one.");
      return 1;
    }
    if (!csg::ReadSilhouette(path, this->BackgroundFileName, options, silhouette, &error))
    {
      vtkErrorMacro(<< error);
      return 1;
    }
  }
  if (camera.Width > 0 && (camera.Width != silhouette.Width || camera.Height != silhouette.Height))
  {
    vtkErrorMacro("The image is " << silhouette.Width << "x" << silhouette.Height
                                  << ", the camera's " << camera.Width << "x" << camera.Height
                                  << ".");
    return 1;
  }
  this->UpdateProgress(0.5);

  double nearDepth = this->NearDepth, farDepth = this->FarDepth;
  if (this->UseBoundingBox)
  {
    const double boxMin[3] = { this->Bounds[0], this->Bounds[2], this->Bounds[4] };
    const double boxMax[3] = { this->Bounds[1], this->Bounds[3], this->Bounds[5] };
    if (!csg::BoxDepthRange(camera, boxMin, boxMax, nearDepth, farDepth, &error))
    {
      vtkErrorMacro("Bounds: " << error);
      return 1;
    }
  }
  csg::Mesh cone;
  if (!csg::MakeSilhouetteCone(camera, silhouette, nearDepth, farDepth, cone, &error))
  {
    vtkErrorMacro("Cone: " << error);
    return 1;
  }
  vtkCSGDataConversion::SetPolygons(cone.Points, cone.FacetOffsets, cone.FacetVertices, output);
  int holes = 0;
  for (const csg::SilhouetteRegion& region : silhouette.Regions)
  {
    holes += static_cast<int>(region.Holes.size());
  }
  using vtkCSGDataConversion::AddFieldArray;
  vtkFieldData* fieldData = output->GetFieldData();
  AddFieldArray<vtkIntArray>(fieldData, "Regions", { static_cast<int>(silhouette.Regions.size()) });
  AddFieldArray<vtkIntArray>(fieldData, "Holes", { holes });
  AddFieldArray<vtkIntArray>(
    fieldData, "ConeFacets", { static_cast<int>(cone.GetNumberOfFacets()) });
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSilhouetteConeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const auto print = [&](const char* name, const double* values, int count) {
    os << indent << name << ":";
    for (int i = 0; i < count; ++i)
    {
      os << " " << values[i];
    }
    os << "\n";
  };
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "BackgroundFileName: " << this->BackgroundFileName << "\n";
  os << indent << "CameraIndex: " << this->CameraIndex << "\n";
  print("Intrinsics", this->Intrinsics, 9);
  print("Rotation", this->Rotation, 9);
  print("Translation", this->Translation, 3);
}
