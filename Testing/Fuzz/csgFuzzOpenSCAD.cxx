// SPDX-License-Identifier: BSD-3-Clause
// The OpenSCAD .csg importer: any text is read or refused with a message ("line L, column C:
// ..." where a construct is at fault, or that the model is empty); a model it reads is a valid
// scene, which the JSON format writes and reads back unchanged.
#include "csgFuzzScene.h"
#include "csgSceneOpenSCAD.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  csg::Scene scene;
  std::string error;
  if (!csg::ReadSceneOpenSCAD(
        std::string(reinterpret_cast<const char*>(data), size), scene, &error))
  {
    csgfuzz::Require(!error.empty(), "a refusal says why");
    return 0;
  }
  csgfuzz::RequireSceneRoundTrip(scene, "OpenSCAD model as scene JSON");
  return 0;
}
