// SPDX-License-Identifier: BSD-3-Clause
// The property both scene readers' fuzz targets check of what they read.
#ifndef csgFuzzScene_h
#define csgFuzzScene_h

#include "csgFuzzCheck.h"
#include "csgSceneJSON.h"

namespace csgfuzz
{
/** A scene read is valid: the JSON format writes it and reads it back to the same text. */
inline void RequireSceneRoundTrip(const csg::Scene& scene, const char* what)
{
  csg::Scene again;
  RequireRoundTrip(
    csg::WriteSceneJSON(scene),
    [&](const std::string& text, std::string* error) {
      return csg::ReadSceneJSON(text, again, error);
    },
    [&] { return csg::WriteSceneJSON(again); }, what);
}
}

#endif
