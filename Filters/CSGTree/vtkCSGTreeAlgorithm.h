// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSGTreeAlgorithm
 * @brief   superclass for algorithms that produce a vtkCSGTree
 *
 * The counterpart of vtkPolyDataAlgorithm for vtkCSGTree: one input port
 * taking a vtkCSGTree (sources set zero ports) and one output port. Because
 * vtkDataObjectTypes cannot create a vtkCSGTree by name, RequestDataObject
 * creates the outputs here. Subclasses override RequestData.
 */

#ifndef vtkCSGTreeAlgorithm_h
#define vtkCSGTreeAlgorithm_h

#include "vtkAlgorithm.h"
#include "vtkCSGFiltersCSGTreeModule.h" // for export macro

class vtkCSGTree;
class vtkDataObject;

class VTKCSGFILTERSCSGTREE_EXPORT vtkCSGTreeAlgorithm : public vtkAlgorithm
{
public:
  static vtkCSGTreeAlgorithm* New();
  vtkTypeMacro(vtkCSGTreeAlgorithm, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The output tree of a port. */
  vtkCSGTree* GetOutput();
  vtkCSGTree* GetOutput(int port);
  ///@}

  /** Connects a tree directly as input (a trivial producer is made). */
  void SetInputData(vtkDataObject* input);

  /** Dispatches the pipeline passes to the Request* methods below. */
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

protected:
  vtkCSGTreeAlgorithm();
  ~vtkCSGTreeAlgorithm() override;

  /** Puts a vtkCSGTree on every output port that lacks one. */
  virtual int RequestDataObject(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  /** Does nothing and succeeds; subclasses produce their output here. */
  virtual int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

private:
  vtkCSGTreeAlgorithm(const vtkCSGTreeAlgorithm&) = delete;
  void operator=(const vtkCSGTreeAlgorithm&) = delete;
};

#endif
