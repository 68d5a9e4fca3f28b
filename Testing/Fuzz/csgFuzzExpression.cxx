// SPDX-License-Identifier: BSD-3-Clause
// The boolean expression parser: any text is parsed or refused with a column and a message;
// a parsed function's canonical text parses to the same function.
#include "csgBooleanFunction.h"
#include "csgFuzzCheck.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  const int inputs = 1 + data[0] % 70; // one or two words of indicators
  const std::string expression(reinterpret_cast<const char*>(data) + 1, size - 1);
  csg::ParseError error;
  const auto f = csg::BooleanFunction::Parse(expression, inputs, &error);
  if (!f)
  {
    csgfuzz::Require(!error.Message.empty() && error.Column >= 1 &&
        error.Column <= static_cast<int>(expression.size()) + 1,
      "a refusal names its column");
    return 0;
  }
  const auto again = csg::BooleanFunction::Parse(f->ToString(), inputs, &error);
  csgfuzz::Require(again != nullptr, "the canonical text parses: " + f->ToString());
  csg::IndicatorVector indicators(inputs);
  uint64_t bits = 0x9E3779B97F4A7C15ull ^ size;
  for (int sample = 0; sample < 64; ++sample)
  {
    for (int i = 0; i < inputs; ++i)
    {
      bits = bits * 6364136223846793005ull + 1442695040888963407ull;
      indicators.Set(i, (bits >> 33) & 1u);
    }
    csgfuzz::Require(f->Evaluate(indicators) == again->Evaluate(indicators),
      "the canonical text is the same function: " + f->ToString());
  }
  return 0;
}
