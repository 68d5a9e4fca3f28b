// SPDX-License-Identifier: BSD-3-Clause
// The camera readers (JSON, Middlebury _par.txt; the first byte chooses): any text is read or
// refused with a message; cameras read are valid, and their JSON reads back unchanged.
#include "csgCamera.h"
#include "csgFuzzCheck.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<csg::Camera> cameras;
  std::string error;
  const bool read = data[0] % 2 ? csg::ReadMiddleburyCameras(text, cameras, &error)
                                : csg::ReadCamerasJSON(text, cameras, &error);
  if (!read)
  {
    csgfuzz::Require(!error.empty(), "a refusal says why");
    return 0;
  }
  for (const csg::Camera& camera : cameras)
  {
    csgfuzz::Require(csg::ValidateCamera(camera, &error), "a camera read is valid: " + error);
  }
  const std::string written = csg::WriteCamerasJSON(cameras);
  std::vector<csg::Camera> again;
  csgfuzz::RequireRoundTrip(
    written,
    [&](const std::string& t, std::string* e) { return csg::ReadCamerasJSON(t, again, e); },
    [&] { return csg::WriteCamerasJSON(again); }, "cameras");
  return 0;
}
