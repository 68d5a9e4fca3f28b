// SPDX-License-Identifier: BSD-3-Clause
// What the fuzz targets share: a failed property aborts, so that libFuzzer keeps the input.
#ifndef csgFuzzCheck_h
#define csgFuzzCheck_h

#include <cstdio>
#include <cstdlib>
#include <string>

namespace csgfuzz
{
inline void Require(bool holds, const std::string& property)
{
  if (!holds)
  {
    std::fprintf(stderr, "property violated: %s\n", property.c_str());
    std::abort();
  }
}

/** Parsing, writing and parsing again must reach a fixed point: the second text is the first. */
template <class Read, class Write>
void RequireRoundTrip(const std::string& written, Read read, Write write, const char* what)
{
  std::string error;
  Require(
    read(written, &error), std::string(what) + ": its own output does not read back: " + error);
  Require(write() == written, std::string(what) + ": written, read and written again differs");
}
}

#endif
