// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSGTreeReader
 * @brief   reads a CSG tree from a scene file
 *
 * The format follows the extension: `.json` (canonical `.csg.json`, see
 * csgSceneJSON.h), `.csg`, OpenSCAD's exported CSG tree (see
 * csgSceneOpenSCAD.h; its $fn, $fa and $fs go to vtkCSGTree::GetOpenSCADFacets
 * for meshing), or `.scad`, an OpenSCAD program, which OpenSCADExecutable
 * (OpenSCAD's own evaluator of the language) turns into the `.csg` tree it
 * exports. The readers are iterative, so million-primitive and million-level
 * trees load.
 *
 * A missing or malformed file, a missing OpenSCAD or its errors (quoted) are
 * reported with vtkErrorMacro naming the file, and give an empty tree. OpenSCAD
 * runs at most OpenSCADTimeout seconds, and AbortExecute stops it.
 *
 * @sa vtkCSGTreeWriter vtkCSGTree
 */

#ifndef vtkCSGTreeReader_h
#define vtkCSGTreeReader_h

#include "vtkCSGFiltersCSGTreeModule.h" // for export macro
#include "vtkCSGTreeAlgorithm.h"

#include <string> // for std::string

class VTKCSGFILTERSCSGTREE_EXPORT vtkCSGTreeReader : public vtkCSGTreeAlgorithm
{
public:
  static vtkCSGTreeReader* New();
  vtkTypeMacro(vtkCSGTreeReader, vtkCSGTreeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The scene file (`.csg.json`, `.csg` or `.scad`). */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /** The OpenSCAD program that evaluates `.scad` files (default `openscad`, found on PATH). */
  vtkSetStdStringFromCharMacro(OpenSCADExecutable);
  vtkGetCharFromStdStringMacro(OpenSCADExecutable);
  ///@}

  ///@{
  /** Seconds OpenSCAD may take to evaluate a `.scad` (default 300); longer is an error. */
  vtkSetClampMacro(OpenSCADTimeout, double, 0.001, VTK_DOUBLE_MAX);
  vtkGetMacro(OpenSCADTimeout, double);
  ///@}

  /** Whether the name has an extension this reader knows. */
  static bool CanReadFileName(const std::string& fileName);

protected:
  vtkCSGTreeReader();
  ~vtkCSGTreeReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::string FileName;
  std::string OpenSCADExecutable = "openscad";
  double OpenSCADTimeout = 300;

private:
  /** OpenSCAD's CSG tree of the program FileName (its standard output), or false with a
   * message. */
  bool EvaluateOpenSCAD(std::string& tree, std::string& error);

  vtkCSGTreeReader(const vtkCSGTreeReader&) = delete;
  void operator=(const vtkCSGTreeReader&) = delete;
};

#endif
