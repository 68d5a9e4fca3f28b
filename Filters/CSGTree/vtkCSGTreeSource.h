// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSGTreeSource
 * @brief   the procedural test scenes of the CSG tree layout paper
 *
 * The scenes of Ulyanov, Bogolepov and Turlapov (§4, Table 2), made by the
 * VTK-free csgPaperScenes.h and deterministic for a given Size and Seed:
 *   - City: buildings of boxes and cylinders with windows subtracted; Size is
 *     the primitive budget (Table 2: 3385, 343589, 987218);
 *   - Cheese: a bevelled block minus Size spheres (1000, 8000, 32000);
 *   - Satellites: a planet and Size satellites of 5 primitives on circular
 *     orbits (17513, 224013), independent objects flattened into one tree (a
 *     balanced union of the instances) at orbit time Time.
 * The trees are as a modeller would write them; vtkCSGTreeOptimizer is what
 * makes them fast to trace.
 *
 * @sa vtkCSGTreeOptimizer vtkCSGReferenceRenderer
 */

#ifndef vtkCSGTreeSource_h
#define vtkCSGTreeSource_h

#include "vtkCSGFiltersCSGTreeModule.h" // for export macro
#include "vtkCSGTreeAlgorithm.h"

class VTKCSGFILTERSCSGTREE_EXPORT vtkCSGTreeSource : public vtkCSGTreeAlgorithm
{
public:
  static vtkCSGTreeSource* New();
  vtkTypeMacro(vtkCSGTreeSource, vtkCSGTreeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Scenes
  {
    CITY = 0,
    CHEESE = 1,
    SATELLITES = 2
  };

  ///@{
  /** Which scene (default CITY). */
  vtkSetClampMacro(Scene, int, CITY, SATELLITES);
  vtkGetMacro(Scene, int);
  void SetSceneToCity() { this->SetScene(CITY); }
  void SetSceneToCheese() { this->SetScene(CHEESE); }
  void SetSceneToSatellites() { this->SetScene(SATELLITES); }
  ///@}

  ///@{
  /** City primitives, cheese holes or satellites (default 1000). */
  vtkSetClampMacro(Size, int, 1, VTK_INT_MAX);
  vtkGetMacro(Size, int);
  ///@}

  /** The Size of the paper's configuration variant 0, 1, 2 (a, b, c) of a scene. */
  static int GetPaperSize(int scene, int variant);

  ///@{
  /** Seed of the generator (default 1). */
  vtkSetMacro(Seed, vtkTypeUInt64);
  vtkGetMacro(Seed, vtkTypeUInt64);
  ///@}

  /**
   * The seed as a vtkIdType, for wrappers without 64-bit unsigned integers
   * (ParaView 5.11's client-server wrapper skips SetSeed). Seeds are
   * non-negative: a negative one is an error and leaves the seed unchanged.
   */
  void SetSeedAsIdType(vtkIdType seed);

  ///@{
  /** Orbit time of the satellites (default 0); the other scenes ignore it. */
  vtkSetMacro(Time, double);
  vtkGetMacro(Time, double);
  ///@}

protected:
  vtkCSGTreeSource();
  ~vtkCSGTreeSource() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Scene;
  int Size;
  vtkTypeUInt64 Seed;
  double Time;

private:
  vtkCSGTreeSource(const vtkCSGTreeSource&) = delete;
  void operator=(const vtkCSGTreeSource&) = delete;
};

#endif
