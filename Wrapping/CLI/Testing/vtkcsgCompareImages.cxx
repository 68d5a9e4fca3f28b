// SPDX-License-Identifier: BSD-3-Clause
// The checks of the CLI's image tests, one line of figures each, exit 1 on failure:
//
//   vtkcsgCompareImages buffers TEST.vti REFERENCE.vti MIN_AGREEMENT MAX_DEPTH_ERROR
//     PrimitiveId equal on at least MIN_AGREEMENT of the pixels, at least 1% of the
//     reference's pixels hit, and Depth within MAX_DEPTH_ERROR relative where both hit the
//     same primitive (the render buffers of one backend against the other's).
//   vtkcsgCompareImages image TEST.png BASELINE.png MAX_ERROR DIFFERENCE.png
//     vtkImageDifference pixel by pixel (no shift, no averaging, 16 levels of tolerance per
//     pixel), failing when the thresholded error per pixel exceeds MAX_ERROR; the
//     difference image is written on failure. (vtkTesting's own test allows shifts and
//     averages, which forgive a different shading altogether.)
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkXMLImageDataReader.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
vtkDataArray* PointArray(vtkImageData* image, const char* name, const char* path)
{
  vtkDataArray* array = image->GetPointData()->GetArray(name);
  if (!array)
  {
    std::cerr << path << ": no " << name << " array" << std::endl;
  }
  return array;
}

int CompareBuffers(
  const char* testPath, const char* referencePath, double minAgreement, double maxDepthError)
{
  vtkNew<vtkXMLImageDataReader> test, reference;
  test->SetFileName(testPath);
  reference->SetFileName(referencePath);
  test->Update();
  reference->Update();
  vtkImageData* a = test->GetOutput();
  vtkImageData* b = reference->GetOutput();
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1] || da[0] * da[1] == 0)
  {
    std::cerr << "sizes differ or are empty: " << da[0] << "x" << da[1] << " and " << db[0] << "x"
              << db[1] << std::endl;
    return 1;
  }
  vtkDataArray* idsA = PointArray(a, "PrimitiveId", testPath);
  vtkDataArray* idsB = PointArray(b, "PrimitiveId", referencePath);
  vtkDataArray* faceA = PointArray(a, "FaceId", testPath);
  vtkDataArray* faceB = PointArray(b, "FaceId", referencePath);
  vtkDataArray* depthA = PointArray(a, "Depth", testPath);
  vtkDataArray* depthB = PointArray(b, "Depth", referencePath);
  if (!idsA || !idsB || !faceA || !faceB || !depthA || !depthB)
  {
    return 1;
  }
  const vtkIdType pixels = idsA->GetNumberOfTuples();
  vtkIdType sameId = 0, sameFace = 0, hits = 0, compared = 0;
  double worstDepth = 0;
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    const double id = idsB->GetComponent(p, 0);
    hits += id >= 0;
    if (idsA->GetComponent(p, 0) != id)
    {
      continue;
    }
    ++sameId;
    sameFace += faceA->GetComponent(p, 0) == faceB->GetComponent(p, 0);
    if (id >= 0)
    {
      const double referenceDepth = depthB->GetComponent(p, 0);
      worstDepth = std::max(
        worstDepth, std::fabs(depthA->GetComponent(p, 0) - referenceDepth) / referenceDepth);
      ++compared;
    }
  }
  const double agreement = double(sameId) / pixels;
  std::cout << "pixels " << pixels << ", reference hits " << hits << ", PrimitiveId agreement "
            << agreement << ", FaceId agreement " << double(sameFace) / pixels
            << ", worst relative Depth error " << worstDepth << " over " << compared << " pixels"
            << std::endl;
  bool ok = true;
  if (hits * 100 < pixels)
  {
    std::cerr << "the reference hits under 1% of the pixels: nothing to compare" << std::endl;
    ok = false;
  }
  if (agreement < minAgreement)
  {
    std::cerr << "PrimitiveId agreement " << agreement << " < " << minAgreement << std::endl;
    ok = false;
  }
  if (!(worstDepth <= maxDepthError))
  {
    std::cerr << "relative Depth error " << worstDepth << " > " << maxDepthError << std::endl;
    ok = false;
  }
  return ok ? 0 : 1;
}

int CompareImage(
  const char* testPath, const char* baselinePath, double maxError, const char* differencePath)
{
  vtkNew<vtkPNGReader> test, baseline;
  for (auto* reader : { test.Get(), baseline.Get() })
  {
    if (!reader->CanReadFile(reader == test ? testPath : baselinePath))
    {
      std::cerr << (reader == test ? testPath : baselinePath) << ": not a PNG image" << std::endl;
      return 1;
    }
  }
  test->SetFileName(testPath);
  baseline->SetFileName(baselinePath);
  baseline->Update();
  test->Update();
  int dt[3], db[3];
  test->GetOutput()->GetDimensions(dt);
  baseline->GetOutput()->GetDimensions(db);
  if (dt[0] != db[0] || dt[1] != db[1])
  {
    std::cerr << "sizes differ: " << dt[0] << "x" << dt[1] << " and baseline " << db[0] << "x"
              << db[1] << std::endl;
    return 1;
  }
  vtkNew<vtkImageDifference> difference;
  difference->SetInputConnection(test->GetOutputPort());
  difference->SetImageConnection(baseline->GetOutputPort());
  difference->SetThreshold(16);
  difference->AllowShiftOff();
  difference->AveragingOff();
  difference->Update();
  const double perPixel = difference->GetThresholdedError() / (double(dt[0]) * dt[1]);
  std::cout << "thresholded error per pixel " << perPixel << " (at most " << maxError
            << "), total error " << difference->GetError() << std::endl;
  if (perPixel <= maxError)
  {
    return 0;
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(difference->GetOutputPort());
  writer->SetFileName(differencePath);
  writer->Write();
  std::cerr << "the image differs from " << baselinePath << "; difference in " << differencePath
            << std::endl;
  return 1;
}
}

int main(int argc, char* argv[])
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "buffers" && argc == 6)
  {
    return CompareBuffers(argv[2], argv[3], std::atof(argv[4]), std::atof(argv[5]));
  }
  if (mode == "image" && argc == 6)
  {
    return CompareImage(argv[2], argv[3], std::atof(argv[4]), argv[5]);
  }
  std::cerr << "usage: vtkcsgCompareImages buffers TEST.vti REFERENCE.vti MIN_AGREEMENT "
               "MAX_DEPTH_ERROR\n       vtkcsgCompareImages image TEST.png BASELINE.png "
               "MAX_ERROR DIFFERENCE.png"
            << std::endl;
  return 2;
}
