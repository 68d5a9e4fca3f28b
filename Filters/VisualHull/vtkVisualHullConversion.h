// SPDX-License-Identifier: BSD-3-Clause
// Data conversions shared by vtkSilhouetteConeSource and vtkVisualHull: polydata, images and
// settings to and from the kernel's types. No geometry here.
#ifndef vtkVisualHullConversion_h
#define vtkVisualHullConversion_h

#include "csgMesh.h"
#include "csgSilhouette.h"

#include <opencv2/core.hpp>

#include <string>

class vtkImageData;
class vtkPolyData;
class vtkSilhouetteAlgorithm;

namespace vtkVisualHullConversion
{
/** The polygons of `input`; false with a message when it has none, or other kinds of cells.
 * Closedness and orientation are the kernel's to check. */
bool PolyDataToMesh(vtkPolyData* input, csg::Mesh& mesh, std::string* error);

/** A 2D unsigned char image of 1 to 4 components as an OpenCV image: rows top to bottom (VTK
 * keeps them bottom to top), BGR order for colour, alpha dropped. */
bool ImageToMat(vtkImageData* image, cv::Mat& mat, std::string* error);

/** The silhouette extraction settings of either filter. */
csg::SilhouetteOptions SilhouetteOptionsOf(vtkSilhouetteAlgorithm* algorithm);

/** The folder of a file path ("." for a bare name), with a trailing separator. */
std::string DirectoryOf(const std::string& path);
}

#endif
