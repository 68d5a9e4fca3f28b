// SPDX-License-Identifier: BSD-3-Clause
// The VTP check of vtkcsgMeshFileCheck.h: the XML parsed by VTK's own parser (expat), its
// Piece and DataArray declarations (counts, types, components) and the headers of their
// compressed data (block count, block sizes, compressed sizes) checked before
// vtkXMLPolyDataReader acts on them.
#include "vtkcsgMeshFileCheck.h"

#include "vtkBase64Utilities.h"
#include "vtkByteSwap.h"
#include "vtkNew.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace vtkcsg
{
namespace
{
// More than any array vtkcsg reads or writes has (points: 3); vtkXMLReader 9.1 looks up a
// name for every declared component, so a forged count keeps it busy for hours.
constexpr uint64_t MaxComponents = 256;
// An uncompressed block larger than any VTK writer makes (32 KiB by default; this allows a
// writer set to 64 MiB): vtkXMLDataParser allocates one before it reads the block.
constexpr uint64_t MaxBlockBytes = uint64_t(1) << 26;
// Bytes of data one byte of compressed data can stand for: LZMA, the strongest of VTK's
// compressors, turns a long run of zeros into about 1/6,800 of it (zlib 1/1,030, LZ4 1/255).
constexpr uint64_t MaxCompressionRatio = 8192;
// The counts a Piece declares: vtkXMLPolyDataReader sizes its arrays by them before reading.
constexpr const char* PieceCounts[] = { "NumberOfPoints", "NumberOfVerts", "NumberOfLines",
  "NumberOfStrips", "NumberOfPolys" };

/** The value of a decimal count attribute, or false when it is not one. */
bool Count(const char* text, uint64_t& value)
{
  value = 0;
  if (!text || !*text)
  {
    return false;
  }
  for (const char* c = text; *c; ++c)
  {
    if (*c < '0' || *c > '9' || value > (UINT64_MAX - 9) / 10)
    {
      return false;
    }
    value = 10 * value + static_cast<uint64_t>(*c - '0');
  }
  return true;
}

/** Where a file's binary data lies and how its blocks are headed. */
struct Layout
{
  std::string Path;
  uint64_t FileSize = 0;
  int64_t Appended = -1; // the appended data's first byte, -1 without any
  bool Base64Appended = false;
  bool Compressed = false;
  bool BigEndian = false;
  uint64_t Word = 4; // header_type UInt32 or UInt64

  /** The most values the file can hold: a value takes a byte at least, before compression. */
  uint64_t MaxValues() const { return Compressed ? FileSize * MaxCompressionRatio : FileSize; }
};

/** Why the count attribute `name` of `element` is more than the file can hold, if it is. */
std::string CheckDeclaredCount(
  const Layout& layout, vtkXMLDataElement* element, const char* name, uint64_t valuesEach)
{
  const char* text = element->GetAttribute(name);
  uint64_t count = 0;
  if (!text)
  {
    return std::string();
  }
  const char* array = element->GetAttribute("Name");
  const std::string where = std::string(element->GetName() ? element->GetName() : "") +
    (array ? " '" + std::string(array).substr(0, 40) + "'" : std::string());
  if (!Count(text, count))
  {
    return where + " declares " + name + "=\"" + std::string(text).substr(0, 24) +
      "\", which is not a count";
  }
  if (count > layout.MaxValues() / valuesEach)
  {
    return where + " declares " + name + "=\"" + text + "\", more than a file of " +
      std::to_string(layout.FileSize) + " bytes can hold";
  }
  return std::string();
}

/**
 * The first `count` words of a compressed array's header at `data` (base64 when `base64`),
 * of which `available` bytes are there; false when they are not all there.
 */
bool HeaderWords(const Layout& layout, const unsigned char* data, size_t available, bool base64,
  size_t count, std::vector<uint64_t>& words)
{
  const size_t bytes = count * layout.Word;
  std::vector<unsigned char> raw(bytes + 3);
  if (base64)
  {
    const size_t encoded = 4 * ((bytes + 2) / 3);
    if (available < encoded ||
      vtkBase64Utilities::DecodeSafely(data, encoded, raw.data(), raw.size()) < bytes)
    {
      return false;
    }
  }
  else if (available < bytes)
  {
    return false;
  }
  else
  {
    std::memcpy(raw.data(), data, bytes);
  }
  words.resize(count);
  for (size_t k = 0; k < count; ++k)
  {
    if (layout.Word == 4)
    {
      uint32_t w;
      std::memcpy(&w, raw.data() + 4 * k, 4);
      layout.BigEndian ? vtkByteSwap::Swap4BE(&w) : vtkByteSwap::Swap4LE(&w);
      words[k] = w;
    }
    else
    {
      uint64_t w;
      std::memcpy(&w, raw.data() + 8 * k, 8);
      layout.BigEndian ? vtkByteSwap::Swap8BE(&w) : vtkByteSwap::Swap8LE(&w);
      words[k] = w;
    }
  }
  return true;
}

/**
 * A compressed array's data starts with its block count, the size of a block, that of the
 * last one, and each block's compressed size: vtkXMLDataParser sizes a table by the count and
 * a buffer by the block size before it reads them, so the table and the compressed blocks
 * must fit in what the file holds there, and a block in what a writer makes.
 */
std::string CheckCompressionHeader(const Layout& layout, vtkXMLDataElement* array)
{
  // As vtkXMLDataReader decides: appended data when there is an offset, whatever the format;
  // inline binary data only when the format says so, ascii otherwise.
  const char* format = array->GetAttribute("format");
  const bool appended = array->GetAttribute("offset") != nullptr;
  std::string text;       // inline: the array's data
  uint64_t at = 0;        // appended: where its data starts in the file
  uint64_t available = 0; // bytes from the data's start to the end of the file or text
  bool base64 = true;
  if (appended)
  {
    uint64_t offset = 0;
    if (layout.Appended < 0 || !Count(array->GetAttribute("offset"), offset) ||
      static_cast<uint64_t>(layout.Appended) + offset > layout.FileSize)
    {
      return "an appended DataArray's offset is not a position within the file";
    }
    at = static_cast<uint64_t>(layout.Appended) + offset;
    available = layout.FileSize - at;
    base64 = layout.Base64Appended;
  }
  else if (format && std::string(format) == "binary")
  {
    text = array->GetCharacterData() ? array->GetCharacterData() : "";
    text.erase(0, text.find_first_not_of(" \t\r\n"));
    available = text.size();
  }
  else
  {
    return std::string();
  }
  // The header's first `count` words, reading only their bytes: an appended array's data
  // runs to the end of the file, and every array is checked.
  const auto header = [&](size_t count, std::vector<uint64_t>& words) {
    const size_t bytes = count * layout.Word;
    const size_t wanted =
      static_cast<size_t>(std::min<uint64_t>(available, base64 ? 4 * ((bytes + 2) / 3) : bytes));
    std::string data;
    if (appended)
    {
      data.resize(wanted);
      std::ifstream in(layout.Path, std::ios::binary);
      in.seekg(static_cast<std::streamoff>(at));
      in.read(&data[0], static_cast<std::streamsize>(wanted));
    }
    else
    {
      data = text.substr(0, wanted);
    }
    return HeaderWords(layout, reinterpret_cast<const unsigned char*>(data.data()), data.size(),
      base64, count, words);
  };
  const uint64_t room = base64 ? available / 4 * 3 : available; // decoded bytes there
  std::vector<uint64_t> words;
  if (!header(1, words) || (3 + words[0]) * layout.Word > room ||
    !header(static_cast<size_t>(3 + words[0]), words))
  {
    return "a compressed DataArray's header counts more blocks than the file holds";
  }
  if (words[1] > MaxBlockBytes || words[2] > words[1])
  {
    return "a compressed DataArray's header declares blocks of " + std::to_string(words[1]) +
      " bytes and a last one of " + std::to_string(words[2]) + " (blocks hold at most " +
      std::to_string(MaxBlockBytes) + " bytes, the last one no more than the others)";
  }
  uint64_t compressed = 0;
  for (size_t k = 3; k < words.size(); ++k)
  {
    compressed += std::min<uint64_t>(words[k], room);
  }
  if (compressed > room - (words.size() * layout.Word))
  {
    return "a compressed DataArray's blocks take more bytes than the file holds";
  }
  return std::string();
}

// The elements whose every child vtkXMLReader takes for an array, whatever its name.
constexpr const char* ArrayContainers[] = { "FieldData", "PointData", "CellData", "Points", "Verts",
  "Lines", "Strips", "Polys" };

std::string CheckElement(const Layout& layout, vtkXMLDataElement* element, bool inContainer)
{
  const std::string elementName = element->GetName() ? element->GetName() : "";
  if (inContainer || elementName == "DataArray")
  {
    // vtkXMLReader reads on with no array for a type it does not know.
    int type = 0;
    if (!element->GetWordTypeAttribute("type", type))
    {
      const char* name = element->GetAttribute("Name");
      const char* declared = element->GetAttribute("type");
      return "DataArray" + (name ? " '" + std::string(name) + "'" : std::string()) +
        " has type \"" + std::string(declared ? declared : "").substr(0, 24) +
        "\", not one of VTK's";
    }
    const char* components = element->GetAttribute("NumberOfComponents");
    uint64_t count = 1;
    if (components && (!Count(components, count) || count < 1 || count > MaxComponents))
    {
      const char* name = element->GetAttribute("Name");
      return "DataArray" + (name ? " '" + std::string(name) + "'" : std::string()) +
        " declares NumberOfComponents=\"" + std::string(components).substr(0, 24) +
        (std::string(components).size() > 24 ? "..." : "") + "\" (a count from 1 to " +
        std::to_string(MaxComponents) + " is expected)";
    }
    const std::string tuples = CheckDeclaredCount(layout, element, "NumberOfTuples", count);
    if (!tuples.empty())
    {
      return tuples;
    }
    if (layout.Compressed)
    {
      const std::string problem = CheckCompressionHeader(layout, element);
      if (!problem.empty())
      {
        return problem;
      }
    }
  }
  else if (elementName == "Piece")
  {
    for (const char* name : PieceCounts)
    {
      const std::string problem = CheckDeclaredCount(layout, element, name, 1);
      if (!problem.empty())
      {
        return problem;
      }
    }
  }
  const bool container = std::any_of(std::begin(ArrayContainers), std::end(ArrayContainers),
    [&](const char* name) { return elementName == name; });
  for (int k = 0; k < element->GetNumberOfNestedElements(); ++k)
  {
    const std::string problem = CheckElement(layout, element->GetNestedElement(k), container);
    if (!problem.empty())
    {
      return problem;
    }
  }
  return std::string();
}
}

std::string CheckVTPFile(const std::string& path)
{
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  // A file that is not well-formed XML is left to the reader, which refuses it itself.
  if (!parser->Parse() || !parser->GetRootElement())
  {
    return std::string();
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  Layout layout;
  layout.Path = path;
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  layout.FileSize = static_cast<uint64_t>(in.tellg());
  layout.Compressed = root->GetAttribute("compressor") != nullptr;
  const char* order = root->GetAttribute("byte_order");
  layout.BigEndian = order && std::string(order) == "BigEndian";
  const char* header = root->GetAttribute("header_type");
  layout.Word = header && std::string(header) == "UInt64" ? 8 : 4;
  if (vtkXMLDataElement* appended = root->FindNestedElementWithName("AppendedData"))
  {
    layout.Appended = parser->GetAppendedDataPosition();
    const char* encoding = appended->GetAttribute("encoding");
    layout.Base64Appended = encoding && std::string(encoding) == "base64";
  }
  return CheckElement(layout, root, false);
}
}
