// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSGTreeRepresentation
 * @brief   shows a vtkCSGTree in ParaView's render view by GPU ray tracing
 *
 * A vtkActor with a vtkOpenGLCSGMapper draws the tree: each fragment traces
 * its camera ray through the tree and writes the hit's depth, so the tree and
 * polygonal representations occlude each other per pixel, and the view's
 * compositing merges the images of several ranks by depth.
 *
 * Data delivery: the view moves data with vtkMPIMoveData, which only knows
 * VTK's own data types, so the tree does not travel. Each rendering rank draws
 * the tree its own pipeline produced (tree sources and readers fill piece 0,
 * the other ranks get an empty tree and draw nothing), and the representation
 * requires distributed rendering so that a client-server session renders on
 * the server too. The view gets the outline of the tree's bounds as the piece
 * and the bounds as geometry bounds: camera resets and the view's size
 * decisions follow the tree. Serial and `mpirun pvbatch` are what the tests
 * run.
 *
 * Selection: the actor is registered for hardware selection, so ParaView's
 * surface selections report cells of the representation's input, with the
 * cell ids that the mapper writes in the selector's id passes: primitive ids
 * (vtkOpenGLCSGMapper draws nothing in those passes before it supports them).
 *
 * @sa vtkOpenGLCSGMapper vtkCSGTree vtkPVRenderView
 */

#ifndef vtkCSGTreeRepresentation_h
#define vtkCSGTreeRepresentation_h

#include "vtkCSGParaViewRepresentationModule.h" // for export macro
#include "vtkNew.h"                             // for vtkNew
#include "vtkPVDataRepresentation.h"

class vtkActor;
class vtkCSGTree;
class vtkOpenGLCSGMapper;
class vtkPolyData;

class VTKCSGPARAVIEWREPRESENTATION_EXPORT vtkCSGTreeRepresentation : public vtkPVDataRepresentation
{
public:
  static vtkCSGTreeRepresentation* New();
  vtkTypeMacro(vtkCSGTreeRepresentation, vtkPVDataRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(
    vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo) override;

  void SetVisibility(bool visible) override;

  ///@{
  /** Forwarded to the actor's property (vtkProperty's defaults). */
  void SetDiffuseColor(double r, double g, double b);
  void SetSpecularColor(double r, double g, double b);
  void SetAmbient(double value);
  void SetDiffuse(double value);
  void SetSpecular(double value);
  void SetSpecularPower(double value);
  ///@}

  ///@{
  /** Forwarded to the actor: where the tree is placed, whether selections see it. */
  void SetPosition(double x, double y, double z);
  void SetOrientation(double x, double y, double z);
  void SetScale(double x, double y, double z);
  void SetPickable(int pickable);
  ///@}

  /** Forwarded to the mapper (vtkOpenGLCSGMapper::SetMaxTreeHeight). */
  void SetMaxTreeHeight(int height);

protected:
  vtkCSGTreeRepresentation();
  ~vtkCSGTreeRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  vtkNew<vtkCSGTree> Tree;     // this rank's tree, a shallow copy of the input
  vtkNew<vtkPolyData> Outline; // what the view delivers: the box of the tree's bounds
  double Bounds[6];            // the tree's bounds, uninitialized when empty or unbounded
  vtkNew<vtkOpenGLCSGMapper> Mapper;
  vtkNew<vtkActor> Actor;

private:
  vtkCSGTreeRepresentation(const vtkCSGTreeRepresentation&) = delete;
  void operator=(const vtkCSGTreeRepresentation&) = delete;
};

#endif
