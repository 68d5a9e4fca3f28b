// SPDX-License-Identifier: BSD-3-Clause
// The .csg.json reader: any text is read or refused with a message; what it reads, written
// and read again, writes the same text.
#include "csgFuzzScene.h"
#include "csgSceneJSON.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  csg::Scene scene;
  std::string error;
  if (!csg::ReadSceneJSON(std::string(reinterpret_cast<const char*>(data), size), scene, &error))
  {
    csgfuzz::Require(!error.empty(), "a refusal says why");
    return 0;
  }
  csgfuzz::RequireSceneRoundTrip(scene, "scene JSON");
  return 0;
}
