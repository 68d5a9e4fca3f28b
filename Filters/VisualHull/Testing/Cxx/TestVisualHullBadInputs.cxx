// SPDX-License-Identifier: BSD-3-Clause
// Bad inputs of vtkVisualHull and vtkSilhouetteConeSource: each gives one error naming the
// problem and an empty output.
#include "vtkVisualHullTestUtilities.h"

#include "vtkSilhouetteConeSource.h"
#include "vtkVisualHull.h"

#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <functional>

namespace
{
using namespace vtkVisualHullTest;

bool ExpectError(
  vtkPolyDataAlgorithm* algorithm, const std::string& mention, const std::string& what)
{
  vtkNew<ErrorObserver> errors;
  algorithm->AddObserver(vtkCommand::ErrorEvent, errors);
  algorithm->Update();
  const bool ok = errors->Mentions(mention) && algorithm->GetOutput()->GetNumberOfCells() == 0;
  if (!ok)
  {
    std::cerr << "FAILED: " << what << ": expected an error mentioning '" << mention
              << "' and an empty output; got " << errors->Errors.size() << " error(s)"
              << (errors->Errors.empty() ? std::string() : ", first: " + errors->Errors[0])
              << " and " << algorithm->GetOutput()->GetNumberOfCells() << " cells" << std::endl;
  }
  return ok;
}

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path) << text;
}

vtkSmartPointer<vtkVisualHull> HullOf(const std::string& cameraFile)
{
  auto hull = vtkSmartPointer<vtkVisualHull>::New();
  hull->SetCameraFileName(cameraFile.c_str());
  hull->SetNearDepth(0.5 * Distance);
  hull->SetFarDepth(2 * Distance);
  return hull;
}
}

int TestVisualHullBadInputs(int, char*[])
{
  const std::string cameraFile = WriteViews(UnitSphere(), 2, "bad-views");
  bool ok = true;

  vtkNew<vtkVisualHull> nothing;
  ok &= ExpectError(nothing, "No input", "no input");
  ok &= ExpectError(HullOf("bad-views/missing.json"), "missing.json", "missing camera file");

  WriteText("bad-views/malformed.json", "[{\"image\": \"view000.png\", \"K\": [1, 2]}]");
  ok &= ExpectError(HullOf("bad-views/malformed.json"), "malformed.json", "malformed camera file");

  // A camera file whose view names an image that is not there.
  std::ifstream in(cameraFile);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  WriteText("bad-views/lost.json", text.replace(text.find("view001.png"), 11, "nothere.png"));
  ok &= ExpectError(HullOf("bad-views/lost.json"), "nothere.png", "missing image");

  // A black image: no silhouette, so no cone.
  cv::imwrite("bad-views/view001.png", cv::Mat::zeros(Size, Size, CV_8UC1));
  ok &= ExpectError(HullOf(cameraFile), "the silhouette is empty", "empty silhouette");

  auto noDepths = HullOf(cameraFile);
  noDepths->SetFarDepth(0);
  ok &= ExpectError(noDepths, "near < far", "no depth range");

  // An open cone: one triangle.
  vtkNew<vtkPolyData> triangle;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[3] = { 0, 1, 2 };
  cells->InsertNextCell(3, ids);
  triangle->SetPoints(points);
  triangle->SetPolys(cells);
  vtkNew<vtkVisualHull> openCone;
  openCone->AddInputData(triangle);
  ok &= ExpectError(openCone, "closed", "open cone");

  vtkNew<vtkSilhouetteConeSource> noImage;
  noImage->SetNearDepth(1);
  noImage->SetFarDepth(2);
  ok &= ExpectError(noImage, "No image", "cone without an image");

  vtkNew<vtkSilhouetteConeSource> emptyCone;
  emptyCone->SetCameraFileName(cameraFile.c_str());
  emptyCone->SetCameraIndex(1);
  emptyCone->SetNearDepth(1);
  emptyCone->SetFarDepth(2);
  ok &= ExpectError(emptyCone, "the silhouette is empty", "cone of an empty silhouette");

  vtkNew<vtkSilhouetteConeSource> noCamera;
  noCamera->SetCameraFileName(cameraFile.c_str());
  noCamera->SetCameraIndex(5);
  ok &= ExpectError(noCamera, "no camera 5", "camera index out of range");

  vtkNew<vtkSilhouetteConeSource> singular;
  vtkNew<ErrorObserver> errors;
  singular->AddObserver(vtkCommand::ErrorEvent, errors);
  const double zero[12] = { 0 };
  ok &= Check(!singular->SetProjectionMatrix(zero) && errors->Mentions("singular"),
    "a singular projection matrix accepted");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
