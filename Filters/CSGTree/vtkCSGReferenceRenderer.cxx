// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGReferenceRenderer.h"

#include "vtkCSGDataConversion.h"
#include "vtkCSGTree.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "csgReferenceRender.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkCSGReferenceRenderer);

namespace
{
/** A point array of `image` holding a copy of one of the kernel's buffers. */
template <typename ArrayType, typename T>
void AddPointArray(
  vtkImageData* image, const char* name, int components, const std::vector<T>& values)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(image->GetNumberOfPoints());
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  image->GetPointData()->AddArray(array);
}

void AddFieldTuple(vtkImageData* image, const char* name, const double* values, int components)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->InsertNextTuple(values);
  image->GetFieldData()->AddArray(array);
}
}

//------------------------------------------------------------------------------
vtkCSGReferenceRenderer::vtkCSGReferenceRenderer()
  : Width(300)
  , Height(300)
  , Position{ 0, 0, 1 }
  , FocalPoint{ 0, 0, 0 }
  , ViewUp{ 0, 1, 0 }
  , ViewAngle(30)
  , ResetCamera(true)
  , Background{ 0, 0, 0 }
{
}

//------------------------------------------------------------------------------
vtkCSGReferenceRenderer::~vtkCSGReferenceRenderer() = default;

//------------------------------------------------------------------------------
int vtkCSGReferenceRenderer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCSGTree");
  return 1;
}

//------------------------------------------------------------------------------
int vtkCSGReferenceRenderer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Width - 1, 0, this->Height - 1, 0, 0 };
  const double origin[3] = { 0, 0, 0 };
  const double spacing[3] = { 1, 1, 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

//------------------------------------------------------------------------------
// Errors leave the output empty and return 1: a 0 would only add the executive's report.
int vtkCSGReferenceRenderer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkCSGTree* input = vtkCSGTree::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  if (!input || input->IsEmpty())
  {
    if (!vtkCSGTree::IsLaterPiece(outputVector->GetInformationObject(0)))
    {
      vtkErrorMacro("The input tree is empty.");
    }
    return 1;
  }
  csg::ReferenceRenderOptions options;
  options.Width = this->Width;
  options.Height = this->Height;
  options.Camera.Position = csg::Vec3(this->Position);
  options.Camera.FocalPoint = csg::Vec3(this->FocalPoint);
  options.Camera.ViewUp = csg::Vec3(this->ViewUp);
  options.Camera.ViewAngle = this->ViewAngle;
  options.Camera.ResetCamera = this->ResetCamera;
  std::copy(this->Background, this->Background + 3, options.Background.begin());
  if (this->HasObserver(vtkCommand::ProgressEvent) || this->GetAbortExecute())
  {
    options.Progress = [this](double fraction) {
      this->UpdateProgress(fraction);
      return !this->GetAbortExecute();
    };
  }
  const csg::ReferenceImage image = csg::RenderReference(input->GetScene(), options);
  if (!image.Warning.empty())
  {
    vtkWarningMacro(<< image.Warning);
  }
  if (!vtkCSGDataConversion::KernelSucceeded(this, image.Ok, image.ErrorMessage))
  {
    return 1;
  }

  output->SetExtent(0, this->Width - 1, 0, this->Height - 1, 0, 0);
  output->SetOrigin(0, 0, 0);
  output->SetSpacing(1, 1, 1);
  AddPointArray<vtkIntArray>(output, "PrimitiveId", 1, image.PrimitiveId);
  AddPointArray<vtkIntArray>(output, "FaceId", 1, image.FaceId);
  AddPointArray<vtkFloatArray>(output, "Depth", 1, image.Depth);
  AddPointArray<vtkFloatArray>(output, "Normal", 3, image.Normal);
  AddPointArray<vtkUnsignedCharArray>(output, "RGB", 3, image.RGB);
  AddPointArray<vtkIntArray>(output, "Steps", 1, image.Steps);
  output->GetPointData()->SetActiveScalars("RGB");

  AddFieldTuple(output, "MeanStepsPerPixel", &image.MeanStepsPerPixel, 1);
  AddFieldTuple(output, "Milliseconds", &image.Milliseconds, 1);
  const csg::RenderCamera& camera = image.Camera;
  const double cameraPosition[3] = { camera.Position.x, camera.Position.y, camera.Position.z };
  const double cameraFocalPoint[3] = { camera.FocalPoint.x, camera.FocalPoint.y,
    camera.FocalPoint.z };
  const double cameraViewUp[3] = { camera.ViewUp.x, camera.ViewUp.y, camera.ViewUp.z };
  AddFieldTuple(output, "CameraPosition", cameraPosition, 3);
  AddFieldTuple(output, "CameraFocalPoint", cameraFocalPoint, 3);
  AddFieldTuple(output, "CameraViewUp", cameraViewUp, 3);
  AddFieldTuple(output, "CameraViewAngle", &this->ViewAngle, 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkCSGReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "Position: (" << this->Position[0] << ", " << this->Position[1] << ", "
     << this->Position[2] << ")\n";
  os << indent << "FocalPoint: (" << this->FocalPoint[0] << ", " << this->FocalPoint[1] << ", "
     << this->FocalPoint[2] << ")\n";
  os << indent << "ViewUp: (" << this->ViewUp[0] << ", " << this->ViewUp[1] << ", "
     << this->ViewUp[2] << ")\n";
  os << indent << "ViewAngle: " << this->ViewAngle << "\n";
  os << indent << "ResetCamera: " << this->ResetCamera << "\n";
  os << indent << "Background: (" << this->Background[0] << ", " << this->Background[1] << ", "
     << this->Background[2] << ")\n";
}
