// SPDX-License-Identifier: BSD-3-Clause
// The structure check of PCD files: PCL's reader sizes its buffer from the header's POINTS
// before it looks at the body, and trusts the compressed block's sizes.
#include "vtkcsgMeshFileCheck.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace vtkcsg
{
namespace
{
// The header's keywords in the order the format gives them; * marks the optional ones.
constexpr const char* Keywords[] = { "VERSION*", "FIELDS", "SIZE", "TYPE", "COUNT*", "WIDTH",
  "HEIGHT", "VIEWPOINT*", "POINTS", "DATA" };
constexpr int NumberOfKeywords = static_cast<int>(sizeof(Keywords) / sizeof(Keywords[0]));
// Bounds a reader can hold: PCL keeps a cloud's bytes in one buffer indexed by 32 bits.
constexpr uint64_t MaximumBytes = uint64_t(1) << 31;
constexpr size_t MaximumFields = 1024;
constexpr uint64_t MaximumCount = 1 << 16;
constexpr size_t MaximumHeaderLine = 1 << 16;

bool Integer(const std::string& word, uint64_t limit, uint64_t& value)
{
  if (word.empty() || word.find_first_not_of("0123456789") != std::string::npos || word.size() > 12)
  {
    return false;
  }
  value = std::strtoull(word.c_str(), nullptr, 10);
  return value <= limit;
}

bool Number(const std::string& word)
{
  char* end = nullptr;
  std::strtod(word.c_str(), &end);
  return !word.empty() && end == word.c_str() + word.size();
}

std::vector<std::string> Words(const std::string& line)
{
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string word; in >> word;)
  {
    words.push_back(word);
  }
  return words;
}

struct Header
{
  std::vector<std::string> Fields;
  std::vector<uint64_t> Sizes, Counts;
  std::string Types;
  uint64_t Width = 0, Height = 0, Points = 0;
  std::string Data;
};

/** The values of one header line, checked; `keyword` is its index in Keywords. */
std::string ReadHeaderLine(int keyword, const std::vector<std::string>& words, Header& h)
{
  const std::string name = words[0];
  const size_t values = words.size() - 1;
  const size_t fields = h.Fields.size();
  auto perField = [&]() -> std::string {
    return values == fields ? std::string()
                            : name + " has " + std::to_string(values) + " values for " +
        std::to_string(fields) + " fields";
  };
  std::string problem;
  switch (keyword)
  {
    case 1: // FIELDS
      if (values == 0 || values > MaximumFields)
      {
        return "FIELDS names " + std::to_string(values) + " fields";
      }
      h.Fields.assign(words.begin() + 1, words.end());
      // A name is one header word: a control byte (a NUL would cut it short in VTK's array
      // name, and the cloud would be written back with a field missing) is malformed.
      for (size_t k = 0; k < h.Fields.size(); ++k)
      {
        for (const char c : h.Fields[k])
        {
          if (std::iscntrl(static_cast<unsigned char>(c)))
          {
            return "the name of field " + std::to_string(k + 1) + " holds a control byte";
          }
        }
      }
      h.Counts.assign(values, 1);
      return std::string();
    case 2: // SIZE
    case 4: // COUNT
      if (!(problem = perField()).empty())
      {
        return problem;
      }
      for (size_t k = 0; k < values; ++k)
      {
        uint64_t v = 0;
        const bool size = keyword == 2;
        if (!Integer(words[k + 1], size ? 8 : MaximumCount, v) ||
          (size ? !(v == 1 || v == 2 || v == 4 || v == 8) : v == 0))
        {
          return name + " of field '" + h.Fields[k] + "' is '" + words[k + 1] + "'";
        }
        (size ? h.Sizes : h.Counts).push_back(v);
      }
      if (keyword == 4)
      {
        h.Counts.erase(h.Counts.begin(), h.Counts.begin() + static_cast<std::ptrdiff_t>(values));
      }
      return std::string();
    case 3: // TYPE
      if (!(problem = perField()).empty())
      {
        return problem;
      }
      for (size_t k = 0; k < values; ++k)
      {
        const std::string& t = words[k + 1];
        if (!(t == "I" || t == "U" || t == "F") || (t == "F" && h.Sizes[k] < 4))
        {
          return "TYPE of field '" + h.Fields[k] + "' is '" + t + "' (size " +
            std::to_string(h.Sizes[k]) + ")";
        }
        h.Types += t;
      }
      return std::string();
    case 5: // WIDTH
    case 6: // HEIGHT
    case 8: // POINTS
    {
      uint64_t v = 0;
      if (values != 1 || !Integer(words[1], MaximumBytes, v))
      {
        return name + " is not a count below 2^31";
      }
      (keyword == 5 ? h.Width : keyword == 6 ? h.Height : h.Points) = v;
      return std::string();
    }
    case 7: // VIEWPOINT
      if (values != 7)
      {
        return "VIEWPOINT has " + std::to_string(values) + " values (7: tx ty tz qw qx qy qz)";
      }
      for (size_t k = 1; k < words.size(); ++k)
      {
        if (!Number(words[k]))
        {
          return "VIEWPOINT value '" + words[k] + "' is not a number";
        }
      }
      return std::string();
    case 9: // DATA
      if (values != 1 ||
        !(words[1] == "ascii" || words[1] == "binary" || words[1] == "binary_compressed"))
      {
        return "DATA is not ascii, binary or binary_compressed";
      }
      h.Data = words[1];
      return std::string();
    default: // VERSION
      return std::string();
  }
}

std::string CheckAsciiBody(std::istream& in, const Header& h)
{
  uint64_t perPoint = 0;
  for (uint64_t c : h.Counts)
  {
    perPoint += c;
  }
  std::string line;
  uint64_t rows = 0;
  while (rows < h.Points && std::getline(in, line))
  {
    const std::vector<std::string> words = Words(line);
    if (words.empty())
    {
      continue;
    }
    if (words.size() != perPoint)
    {
      return "point " + std::to_string(rows) + " has " + std::to_string(words.size()) +
        " values, the fields " + std::to_string(perPoint);
    }
    for (const std::string& word : words)
    {
      if (!Number(word))
      {
        return "point " + std::to_string(rows) + " has '" + word.substr(0, 32) + "', not a number";
      }
    }
    ++rows;
  }
  return rows == h.Points ? std::string()
                          : "holds " + std::to_string(rows) + " of the " +
      std::to_string(h.Points) + " points its header counts";
}
}

bool ReadsAsPCDHeaderLine(const std::string& bytes)
{
  // PCL's header loop goes on after DATA: past empty lines, comments and VERSION, it acts on
  // a line whose first word starts with another keyword (PCL compares prefixes).
  for (size_t begin = 0; begin < bytes.size();)
  {
    const size_t end = std::min(bytes.find('\n', begin), bytes.size());
    const size_t first = bytes.find_first_not_of(" \t\r\v\f", begin);
    begin = end + 1;
    if (first >= end || bytes[first] == '#' || bytes.compare(first, 7, "VERSION") == 0)
    {
      continue;
    }
    for (const char* keyword : { "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT",
           "VIEWPOINT", "POINTS", "DATA" })
    {
      if (bytes.compare(first, std::strlen(keyword), keyword) == 0)
      {
        return true;
      }
    }
    return false;
  }
  return false;
}

std::string CheckPCDFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const uint64_t fileSize = static_cast<uint64_t>(in.tellg());
  in.seekg(0);
  Header h;
  int last = -1;
  std::string line;
  while (h.Data.empty())
  {
    if (!std::getline(in, line))
    {
      return "the header ends before its DATA line";
    }
    if (line.size() > MaximumHeaderLine)
    {
      return "a header line is longer than " + std::to_string(MaximumHeaderLine) + " bytes";
    }
    const std::vector<std::string> words = Words(line);
    if (words.empty() || words[0][0] == '#')
    {
      continue;
    }
    int keyword = last + 1;
    while (keyword < NumberOfKeywords &&
      words[0] + (Keywords[keyword][std::strlen(Keywords[keyword]) - 1] == '*' ? "*" : "") !=
        Keywords[keyword])
    {
      if (Keywords[keyword][std::strlen(Keywords[keyword]) - 1] != '*')
      {
        return "header line '" + words[0].substr(0, 32) + "' where " + Keywords[keyword] +
          " belongs";
      }
      ++keyword;
    }
    if (keyword == NumberOfKeywords)
    {
      return "header line '" + words[0].substr(0, 32) + "' out of place";
    }
    const std::string problem = ReadHeaderLine(keyword, words, h);
    if (!problem.empty())
    {
      return problem;
    }
    last = keyword;
  }
  if (h.Width * h.Height != h.Points)
  {
    return "WIDTH x HEIGHT is not POINTS";
  }
  uint64_t step = 0;
  for (size_t k = 0; k < h.Fields.size(); ++k)
  {
    step += h.Sizes[k] * h.Counts[k];
  }
  if (step * h.Points >= MaximumBytes)
  {
    return "its points take 2^31 bytes or more";
  }
  for (const char* axis : { "x", "y", "z" })
  {
    size_t k = 0;
    while (k < h.Fields.size() && h.Fields[k] != axis)
    {
      ++k;
    }
    if (k == h.Fields.size() || h.Types[k] != 'F' || h.Counts[k] != 1)
    {
      return std::string("has no field '") + axis + "' of one float";
    }
  }
  const uint64_t body = static_cast<uint64_t>(in.tellg());
  const uint64_t left = fileSize - body;
  if (h.Data == "ascii")
  {
    return CheckAsciiBody(in, h);
  }
  if (h.Data != "ascii")
  {
    std::string start(static_cast<size_t>(std::min<uint64_t>(left, MaximumHeaderLine)), '\0');
    in.read(&start[0], static_cast<std::streamsize>(start.size()));
    in.clear();
    in.seekg(static_cast<std::streamoff>(body));
    if (ReadsAsPCDHeaderLine(start))
    {
      return "its binary body begins like a header line, which PCL would read as one";
    }
  }
  if (h.Data == "binary")
  {
    return left >= step * h.Points ? std::string()
                                   : "its binary body holds " + std::to_string(left) +
        " bytes for " + std::to_string(step * h.Points);
  }
  uint32_t sizes[2] = { 0, 0 }; // compressed, uncompressed
  if (left < sizeof sizes || !in.read(reinterpret_cast<char*>(sizes), sizeof sizes))
  {
    return "its compressed body has no sizes";
  }
  if (sizes[0] > left - sizeof sizes)
  {
    return "its compressed block claims " + std::to_string(sizes[0]) + " bytes of the " +
      std::to_string(left - sizeof sizes) + " left";
  }
  if (sizes[1] != step * h.Points)
  {
    return "its compressed block unpacks to " + std::to_string(sizes[1]) + " bytes, the points " +
      std::to_string(step * h.Points);
  }
  return std::string();
}
}
