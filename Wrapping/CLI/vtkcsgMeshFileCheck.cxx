// SPDX-License-Identifier: BSD-3-Clause
// The OBJ and STL structure checks (vtkcsgMeshFileCheck.h); the PLY one is
// vtkcsgPLYFileCheck.cxx.
#include "vtkcsgMeshFileCheck.h"

#include <vtksys/SystemTools.hxx>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace vtkcsg
{
namespace
{
// One 1-based (or negative, counted back) OBJ index of a list of `count` entries.
bool OBJIndex(const std::string& text, long long count)
{
  char* end = nullptr;
  const long long index = std::strtoll(text.c_str(), &end, 10);
  return !text.empty() && *end == '\0' && index != 0 && index <= count && -index <= count;
}

// "v", "v/vt", "v//vn" or "v/vt/vn", each index within what the file declares before it.
bool OBJVertexReference(const std::string& word, const long long counts[3])
{
  std::string parts[3];
  int part = 0;
  for (char c : word)
  {
    if (c == '/' && ++part > 2)
    {
      return false;
    }
    if (c != '/')
    {
      parts[part] += c;
    }
  }
  const bool texture =
    part == 0 || (part == 2 && parts[1].empty()) || OBJIndex(parts[1], counts[1]);
  return OBJIndex(parts[0], counts[0]) && texture && (part < 2 || OBJIndex(parts[2], counts[2]));
}
}

std::string CheckOBJFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return std::strerror(errno);
  }
  long long counts[3] = { 0, 0, 0 }; // v, vt, vn so far
  std::string line, keyword, word;
  for (long long number = 1; std::getline(in, line); ++number)
  {
    std::istringstream words(line);
    keyword.clear();
    words >> keyword;
    counts[0] += keyword == "v";
    counts[1] += keyword == "vt";
    counts[2] += keyword == "vn";
    if (keyword != "f" && keyword != "l" && keyword != "p")
    {
      continue;
    }
    while (words >> word)
    {
      if (!OBJVertexReference(word, counts))
      {
        return "line " + std::to_string(number) + ": '" + word +
          "' is not a vertex reference within the v, vt and vn lines before it";
      }
    }
  }
  return std::string();
}

std::string CheckSTLFile(const std::string& path)
{
  // Binary STL: an 80-byte header, the triangle count, then 50 bytes a triangle.
  constexpr uint64_t HeaderSize = 84, TriangleSize = 50;
  if (vtksys::SystemTools::DetectFileType(path.c_str()) == vtksys::SystemTools::FileTypeText)
  {
    return std::string(); // vtkSTLReader's ascii parser reports its own errors
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return std::strerror(errno);
  }
  in.seekg(0, std::ios::end);
  const uint64_t size = static_cast<uint64_t>(in.tellg());
  unsigned char count[4] = { 0, 0, 0, 0 };
  in.seekg(80);
  if (size < HeaderSize || !in.read(reinterpret_cast<char*>(count), 4))
  {
    return "a binary STL file shorter than its 84-byte header";
  }
  const uint64_t triangles =
    count[0] | count[1] << 8 | count[2] << 16 | static_cast<uint64_t>(count[3]) << 24;
  if (triangles > (size - HeaderSize) / TriangleSize)
  {
    return "a binary STL file that claims " + std::to_string(triangles) + " triangles but holds " +
      std::to_string((size - HeaderSize) / TriangleSize);
  }
  return std::string();
}
}
