// SPDX-License-Identifier: BSD-3-Clause
// vtkCSGTreeSource: each paper scene at a small size has the documented primitive count,
// is deterministic for a seed and different for another, and renders with hits through
// the optimizer; a negative seed from ParaView is refused.
#include "vtkCSGReferenceRenderer.h"
#include "vtkCSGTreeOptimizer.h"
#include "vtkCSGTreeSource.h"
#include "vtkCSGTreeTestUtilities.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

int TestCSGTreeSource(int, char*[])
{
  using vtkCSGTreeTest::Check;
  bool ok = true;
  struct Case
  {
    int Scene, Size;
    vtkIdType MinPrimitives, MaxPrimitives;
    int MinHits; // of 64 x 48 pixels, the scene framed
    const char* Name;
  };
  // City overshoots its budget by at most one building; cheese adds the two block boxes;
  // satellites have 5 primitives each plus the planet, which looks small framed with
  // the orbits.
  const Case cases[] = { { vtkCSGTreeSource::CITY, 400, 400, 2000, 300, "city" },
    { vtkCSGTreeSource::CHEESE, 100, 102, 102, 300, "cheese" },
    { vtkCSGTreeSource::SATELLITES, 50, 251, 251, 60, "satellites" } };
  for (const Case& c : cases)
  {
    const std::string name = c.Name;
    vtkNew<vtkCSGTreeSource> source;
    source->SetScene(c.Scene);
    source->SetSize(c.Size);
    source->Update();
    vtkCSGTree* tree = source->GetOutput();
    ok &= Check(tree->GetNumberOfPrimitives() >= c.MinPrimitives &&
        tree->GetNumberOfPrimitives() <= c.MaxPrimitives,
      name + ": " + std::to_string(tree->GetNumberOfPrimitives()) + " primitives");

    vtkNew<vtkCSGTreeSource> same, other;
    for (vtkCSGTreeSource* s : { same.Get(), other.Get() })
    {
      s->SetScene(c.Scene);
      s->SetSize(c.Size);
    }
    other->SetSeed(2);
    same->Update();
    other->Update();
    double a[6], b[6], d[6];
    tree->GetBounds(a);
    same->GetOutput()->GetBounds(b);
    other->GetOutput()->GetBounds(d);
    ok &= Check(
      std::equal(a, a + 6, b) && same->GetOutput()->GetNumberOfNodes() == tree->GetNumberOfNodes(),
      name + ": deterministic for a seed");
    ok &= Check(!std::equal(a, a + 6, d) ||
        other->GetOutput()->GetNumberOfNodes() != tree->GetNumberOfNodes() ||
        other->GetOutput()->GetScene().Primitives.back().A.x !=
          tree->GetScene().Primitives.back().A.x,
      name + ": another seed, another scene");

    vtkNew<vtkCSGTreeOptimizer> optimizer;
    optimizer->SetInputConnection(source->GetOutputPort());
    vtkNew<vtkCSGReferenceRenderer> renderer;
    renderer->SetInputConnection(optimizer->GetOutputPort());
    renderer->SetWidth(64);
    renderer->SetHeight(48);
    renderer->Update();
    vtkDataArray* ids = renderer->GetOutput()->GetPointData()->GetArray("PrimitiveId");
    int hits = 0;
    for (vtkIdType p = 0; p < ids->GetNumberOfTuples(); ++p)
    {
      hits += ids->GetComponent(p, 0) >= 0;
    }
    ok &= Check(hits > c.MinHits, name + ": " + std::to_string(hits) + " pixels hit");
  }
  vtkNew<vtkCSGTreeSource> seeded;
  vtkNew<vtkCSGTreeTest::ErrorObserver> observer;
  seeded->AddObserver(vtkCommand::ErrorEvent, observer);
  seeded->SetSeedAsIdType(7);
  ok &= Check(seeded->GetSeed() == 7 && observer->Errors.empty(), "SetSeedAsIdType(7)");
  seeded->SetSeedAsIdType(-1);
  ok &= Check(seeded->GetSeed() == 7 && observer->Mentions("negative"),
    "SetSeedAsIdType(-1) is an error and keeps the seed");
  ok &= Check(vtkCSGTreeSource::GetPaperSize(vtkCSGTreeSource::CHEESE, 1) == 8000, "paper sizes");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
