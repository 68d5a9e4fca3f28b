// SPDX-License-Identifier: BSD-3-Clause
// The OpenSCAD .csg importer: any text is read or refused with "line L, column C: ..."; a
// model it reads is a valid scene, which the JSON format writes and reads back unchanged.
#include "csgFuzzScene.h"
#include "csgSceneOpenSCAD.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  csg::Scene scene;
  std::string error;
  if (!csg::ReadSceneOpenSCAD(std::string(reinterpret_cast<const char*>(data), size), scene, &error))
  {
    csgfuzz::Require(error.rfind("line ", 0) == 0, "a refusal names its line: " + error);
    return 0;
  }
  csgfuzz::RequireSceneRoundTrip(scene, "OpenSCAD model as scene JSON");
  return 0;
}
