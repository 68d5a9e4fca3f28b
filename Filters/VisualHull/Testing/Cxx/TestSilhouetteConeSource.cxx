// SPDX-License-Identifier: BSD-3-Clause
// vtkSilhouetteConeSource: the three ways to give the image (camera file, FileName,
// connected vtkImageData) and the camera (file, K/R/t, 3x4 matrix) give the same closed
// cone, of the volume of a pyramid over the silhouette; a ring's cone has its tunnel.
#include "vtkVisualHullTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkSilhouetteConeSource.h"

#include "csgCamera.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>

namespace
{
using namespace vtkVisualHullTest;

constexpr double Near = 0.5 * Distance, Far = 2 * Distance;

double Field(vtkPolyData* output, const char* name)
{
  vtkDataArray* array = output->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : -1;
}
}

int TestSilhouetteConeSource(int, char*[])
{
  const std::string cameraFile = WriteViews(UnitSphere(), 2, "cone-views");
  std::vector<csg::Camera> cameras;
  std::string error;
  bool ok = Check(csg::ReadCameraFile(cameraFile, cameras, &error), error);
  const csg::Camera& camera = cameras[1];

  vtkNew<vtkSilhouetteConeSource> fromFile;
  fromFile->SetCameraFileName(cameraFile.c_str());
  fromFile->SetCameraIndex(1);
  fromFile->SetNearDepth(Near);
  fromFile->SetFarDepth(Far);
  fromFile->Update();
  vtkPolyData* cone = fromFile->GetOutput();
  const double volume = Volume(cone);
  ok &= Check(CountOpenEdges(cone) == 0, "the cone is not closed");
  ok &= Check(Field(cone, "Regions") == 1 && Field(cone, "Holes") == 0 &&
      Field(cone, "ConeFacets") == cone->GetNumberOfPolys(),
    "field data");
  // A pyramid over the silhouette: area(depth) = A depth^2 / f^2, A about the mask's pixels.
  const cv::Mat mask = cv::imread("cone-views/" + camera.Image, cv::IMREAD_GRAYSCALE);
  const double expected =
    cv::countNonZero(mask) / (Focal * Focal) * (Far * Far * Far - Near * Near * Near) / 3;
  ok &= Check(std::abs(volume / expected - 1) < 0.02,
    "cone volume " + std::to_string(volume) + ", pyramid " + std::to_string(expected));

  // FileName and K, R, t.
  vtkNew<vtkSilhouetteConeSource> explicitCamera;
  explicitCamera->SetFileName(("cone-views/" + camera.Image).c_str());
  explicitCamera->SetIntrinsics(camera.K.data());
  explicitCamera->SetRotation(camera.R.data());
  explicitCamera->SetTranslation(camera.T.data());
  explicitCamera->SetNearDepth(Near);
  explicitCamera->SetFarDepth(Far);
  explicitCamera->Update();
  ok &= Check(
    std::abs(Volume(explicitCamera->GetOutput()) / volume - 1) < 1e-12, "K, R, t: another cone");

  // A connected image (VTK rows bottom up) and a scaled 3x4 matrix.
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(("cone-views/" + camera.Image).c_str());
  vtkNew<vtkSilhouetteConeSource> fromImage;
  fromImage->SetInputConnection(reader->GetOutputPort());
  auto projection = camera.ProjectionMatrix();
  for (double& value : projection)
  {
    value *= -2.5;
  }
  ok &= Check(fromImage->SetProjectionMatrix(projection.data()), "SetProjectionMatrix");
  fromImage->SetNearDepth(Near);
  fromImage->SetFarDepth(Far);
  fromImage->Update();
  ok &= Check(std::abs(Volume(fromImage->GetOutput()) / volume - 1) < 1e-9,
    "image input and 3x4 matrix: another cone");

  // A ring: one region with one hole, a cone with a tunnel (Euler characteristic 0).
  vtkNew<vtkImageData> ring;
  ring->SetDimensions(Size, Size, 1);
  ring->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const double r = std::hypot(i - 63.5, j - 63.5);
      ring->SetScalarComponentFromDouble(i, j, 0, 0, r > 20 && r < 45 ? 255 : 0);
    }
  }
  vtkNew<vtkSilhouetteConeSource> ringCone;
  ringCone->SetInputData(ring);
  ringCone->SetIntrinsics(camera.K.data());
  ringCone->SetRotation(camera.R.data());
  ringCone->SetTranslation(camera.T.data());
  ringCone->SetNearDepth(Near);
  ringCone->SetFarDepth(Far);
  ringCone->Update();
  vtkPolyData* tube = ringCone->GetOutput();
  ok &= Check(Field(tube, "Regions") == 1 && Field(tube, "Holes") == 1, "the ring's hole is lost");
  ok &= Check(CountOpenEdges(tube) == 0, "the ring's cone is not closed");
  vtkNew<vtkFeatureEdges> allEdges;
  allEdges->SetInputData(tube);
  allEdges->BoundaryEdgesOn();
  allEdges->ManifoldEdgesOn();
  allEdges->NonManifoldEdgesOn();
  allEdges->FeatureEdgesOff();
  allEdges->Update();
  const vtkIdType euler = tube->GetNumberOfPoints() - allEdges->GetOutput()->GetNumberOfLines() +
    tube->GetNumberOfPolys();
  ok &= Check(euler == 0, "ring cone Euler characteristic " + std::to_string(euler));
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
