// SPDX-License-Identifier: BSD-3-Clause
// The PLY structure check (vtkcsgMeshFileCheck.h): VTK 9.1's vtkPLYReader trusts the header.
#include "vtkcsgMeshFileCheck.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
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
// vtkPLY reads an ascii row with one fgets into a buffer of this size (BIG_STRING).
constexpr size_t PLYLineBuffer = 4096;

struct PLYType
{
  const char* Name;
  int Size;
  bool Signed;
  bool Float;
};

// The scalar types of the PLY format, under both of their names.
constexpr PLYType PLYTypes[] = { { "char", 1, true, false }, { "int8", 1, true, false },
  { "uchar", 1, false, false }, { "uint8", 1, false, false }, { "short", 2, true, false },
  { "int16", 2, true, false }, { "ushort", 2, false, false }, { "uint16", 2, false, false },
  { "int", 4, true, false }, { "int32", 4, true, false }, { "uint", 4, false, false },
  { "uint32", 4, false, false }, { "float", 4, true, true }, { "float32", 4, true, true },
  { "double", 8, true, true }, { "float64", 8, true, true } };

const PLYType* FindPLYType(const std::string& name)
{
  for (const PLYType& type : PLYTypes)
  {
    if (name == type.Name)
    {
      return &type;
    }
  }
  return nullptr;
}

struct PLYProperty
{
  std::string Name;
  const PLYType* Type = nullptr;  // the value's, a list's items'
  const PLYType* Count = nullptr; // a list's length, null for a scalar
  bool IsFaceIndex = false;       // checked against the vertex count
};

struct PLYElement
{
  std::string Name;
  uint64_t Rows = 0;
  std::vector<PLYProperty> Properties;
};

enum class PLYFormat
{
  Ascii,
  LittleEndian,
  BigEndian
};

// The vertex count face indices are checked against; the header check ensures the element.
uint64_t VertexCount(const std::vector<PLYElement>& elements)
{
  for (const PLYElement& element : elements)
  {
    if (element.Name == "vertex")
    {
      return element.Rows;
    }
  }
  return 0;
}

/** The words of a PLY line as vtkPLY's get_words splits them: at spaces, tabs and carriage
 * returns only, so other white space (a form feed) is part of a word. */
class PLYWords
{
public:
  explicit PLYWords(const std::string& line)
  {
    size_t begin = 0;
    for (size_t k = 0; k <= line.size(); ++k)
    {
      if (k == line.size() || line[k] == ' ' || line[k] == '\t' || line[k] == '\r')
      {
        if (k > begin)
        {
          this->Words.push_back(line.substr(begin, k - begin));
        }
        begin = k + 1;
      }
    }
  }

  /** The next word, as an input stream gives it: once none is left, false from then on. */
  PLYWords& operator>>(std::string& word)
  {
    this->Good = this->Good && this->Next < this->Words.size();
    if (this->Good)
    {
      word = this->Words[this->Next++];
    }
    return *this;
  }
  explicit operator bool() const { return this->Good; }

private:
  std::vector<std::string> Words;
  size_t Next = 0;
  bool Good = true;
};

/** A word of the file for a message: control characters written as \xNN. */
std::string Printable(const std::string& word)
{
  std::string out;
  for (const unsigned char c : word)
  {
    if (c < 0x20 || c == 0x7f)
    {
      const char* digits = "0123456789abcdef";
      out += std::string("\\x") + digits[c >> 4] + digits[c & 15];
    }
    else
    {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string RowName(const PLYElement& element, uint64_t row)
{
  return "element '" + element.Name + "' row " + std::to_string(row);
}

// A PLY body in binary: every row is walked, values decoded only where they must be checked.
class BinaryBody
{
public:
  BinaryBody(std::istream& in, uint64_t size, bool bigEndian)
    : In(in)
    , Remaining(size)
    , BigEndian(bigEndian)
  {
  }

  bool Skip(uint64_t bytes)
  {
    if (bytes > this->Remaining)
    {
      return false;
    }
    this->Remaining -= bytes;
    this->In.seekg(static_cast<std::streamoff>(bytes), std::ios::cur);
    return true;
  }

  // The next value as an integer; false when the file ends first.
  bool Integer(const PLYType& type, int64_t& value)
  {
    unsigned char bytes[8];
    if (static_cast<uint64_t>(type.Size) > this->Remaining ||
      !this->In.read(reinterpret_cast<char*>(bytes), type.Size))
    {
      return false;
    }
    this->Remaining -= type.Size;
    uint64_t bits = 0;
    for (int k = 0; k < type.Size; ++k)
    {
      bits |= static_cast<uint64_t>(bytes[this->BigEndian ? type.Size - 1 - k : k]) << (8 * k);
    }
    const int unused = 64 - 8 * type.Size;
    value =
      type.Signed ? static_cast<int64_t>(bits << unused) >> unused : static_cast<int64_t>(bits);
    return true;
  }

  uint64_t GetRemaining() const { return this->Remaining; }

private:
  std::istream& In;
  uint64_t Remaining;
  bool BigEndian;
};

std::string CheckBinaryBody(
  std::istream& in, uint64_t size, bool bigEndian, const std::vector<PLYElement>& elements)
{
  BinaryBody body(in, size, bigEndian);
  const uint64_t vertices = VertexCount(elements);
  for (const PLYElement& element : elements)
  {
    uint64_t rowSize = 0;
    bool hasList = false;
    for (const PLYProperty& property : element.Properties)
    {
      hasList = hasList || property.Count;
      rowSize += property.Count ? 0 : property.Type->Size;
    }
    if (!hasList)
    {
      if (rowSize != 0 && element.Rows > body.GetRemaining() / rowSize)
      {
        return "element '" + element.Name + "' claims " + std::to_string(element.Rows) +
          " rows of " + std::to_string(rowSize) + " bytes; the file ends before";
      }
      body.Skip(rowSize * element.Rows);
      continue;
    }
    for (uint64_t row = 0; row < element.Rows; ++row)
    {
      for (const PLYProperty& property : element.Properties)
      {
        int64_t length = 1;
        if (property.Count && !body.Integer(*property.Count, length))
        {
          return RowName(element, row) + ": the file ends before it";
        }
        if (length < 0)
        {
          return RowName(element, row) + ": a list of negative length";
        }
        if (!property.IsFaceIndex)
        {
          if (static_cast<uint64_t>(length) > body.GetRemaining() / property.Type->Size ||
            !body.Skip(length * property.Type->Size))
          {
            return RowName(element, row) + ": the file ends before it";
          }
          continue;
        }
        for (int64_t k = 0; k < length; ++k)
        {
          int64_t index;
          if (!body.Integer(*property.Type, index))
          {
            return RowName(element, row) + ": the file ends before it";
          }
          if (index < 0 || static_cast<uint64_t>(index) >= vertices)
          {
            return RowName(element, row) + ": vertex index " + std::to_string(index) +
              " out of range (" + std::to_string(vertices) + " vertices)";
          }
        }
      }
    }
  }
  return std::string();
}

// One word of an ascii row as a number; integers are required where the reader wants one.
bool AsciiValue(const std::string& word, bool integer, double& value)
{
  constexpr double IntegerLimit = 0x1p63;
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end != '\0')
  {
    return false;
  }
  return !integer || (std::abs(value) < IntegerLimit && value == std::trunc(value));
}

// vtkPLY splits a line read by fgets at its newline: a line must fit the buffer, hold no NUL
// and end with a newline.
std::string CheckAsciiLine(const std::string& line, const std::istream& in)
{
  if (line.size() + 2 > PLYLineBuffer)
  {
    return "a line longer than the reader's " + std::to_string(PLYLineBuffer - 2) + " characters";
  }
  if (line.find('\0') != std::string::npos)
  {
    return "a NUL byte in an ascii line";
  }
  return in.eof() ? "the line does not end with a newline" : std::string();
}

std::string CheckAsciiBody(std::istream& in, const std::vector<PLYElement>& elements)
{
  const uint64_t vertices = VertexCount(elements);
  std::string line, word;
  for (const PLYElement& element : elements)
  {
    for (uint64_t row = 0; row < element.Rows; ++row)
    {
      if (!std::getline(in, line))
      {
        return RowName(element, row) + ": the file ends before it";
      }
      const std::string problem = CheckAsciiLine(line, in);
      if (!problem.empty())
      {
        return RowName(element, row) + ": " + problem;
      }
      PLYWords words(line);
      for (const PLYProperty& property : element.Properties)
      {
        double length = 1, value;
        if (property.Count && !(words >> word && AsciiValue(word, true, length) && length >= 0))
        {
          return RowName(element, row) + ": missing or bad list length";
        }
        for (double k = 0; k < length; ++k)
        {
          const bool index = property.IsFaceIndex;
          if (!(words >> word) || !AsciiValue(word, index || !property.Type->Float, value))
          {
            return RowName(element, row) + ": missing or bad value of '" + property.Name + "'";
          }
          if (index && (value < 0 || value >= static_cast<double>(vertices)))
          {
            return RowName(element, row) + ": vertex index " + word + " out of range (" +
              std::to_string(vertices) + " vertices)";
          }
        }
      }
    }
  }
  return std::string();
}

// Whether an item before items[i] has its name.
template <typename Named>
bool NamedBefore(const std::vector<Named>& items, size_t i)
{
  return std::any_of(items.begin(), items.begin() + i,
    [&](const Named& other) { return other.Name == items[i].Name; });
}

// What vtkPLYReader needs of the elements: a vertex element with x, y and z, and, where
// there is a face element, its index list (it crashes without).
std::string CheckPLYElements(const std::vector<PLYElement>& elements)
{
  bool coordinates = false, vertexSeen = false;
  std::string unread; // the first element that is neither 'vertex' nor 'face'
  for (size_t e = 0; e < elements.size(); ++e)
  {
    const PLYElement& element = elements[e];
    const bool read = element.Name == "vertex" || element.Name == "face";
    // vtkPLYReader reads vertex and face rows only, in the file's order, without skipping
    // other elements' rows; and it builds faces on the points read so far.
    if (read && !unread.empty())
    {
      return "element '" + unread + "' comes before '" + element.Name +
        "' (only 'vertex' and 'face' may)";
    }
    if (element.Name == "face" && !vertexSeen)
    {
      return "element 'face' comes before 'vertex'";
    }
    vertexSeen = vertexSeen || element.Name == "vertex";
    if (!read && unread.empty())
    {
      unread = element.Name;
    }
    if (NamedBefore(elements, e))
    {
      return "element '" + element.Name + "' is declared twice";
    }
    if (element.Properties.empty())
    {
      return "element '" + element.Name + "' has no properties"; // vtkPLY frees garbage
    }
    int xyz = 0, indices = 0; // xyz: a bit for each of x, y and z
    for (size_t p = 0; p < element.Properties.size(); ++p)
    {
      const PLYProperty& property = element.Properties[p];
      if (NamedBefore(element.Properties, p))
      {
        return "element '" + element.Name + "' declares property '" + property.Name + "' twice";
      }
      const bool coordinate = !property.Count && property.Name.size() == 1 &&
        property.Name[0] >= 'x' && property.Name[0] <= 'z';
      xyz |= coordinate ? 1 << (property.Name[0] - 'x') : 0;
      indices += property.IsFaceIndex;
    }
    // vtkPLYReader 9.1 goes on reading after it closes a file without them.
    coordinates = coordinates || (element.Name == "vertex" && xyz == 7);
    if (element.Name == "face" && indices != 1)
    {
      return "element 'face' needs one list 'vertex_indices' (or 'vertex_index')";
    }
  }
  return coordinates ? std::string() : "no 'vertex' element with properties x, y and z";
}

std::string CheckPLYHeader(std::istream& in, PLYFormat& format, std::vector<PLYElement>& elements)
{
  std::string line, keyword;
  bool formatSeen = false;
  for (int number = 1; std::getline(in, line); ++number)
  {
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    const std::string problem = CheckAsciiLine(line, in);
    if (!problem.empty())
    {
      return "header line " + std::to_string(number) + ": " + problem;
    }
    PLYWords words(line);
    keyword.clear();
    words >> keyword;
    const std::string where = "header line " + std::to_string(number) + ": ";
    if (number == 1)
    {
      if (keyword != "ply")
      {
        return "not a PLY file (the first line must be 'ply')";
      }
      continue;
    }
    if (keyword.empty())
    {
      // VTK 9.1's header parser reads the words of the line before on an empty one (with an
      // empty vertex element it then crashed in find_element).
      return where + "empty, which VTK's PLY reader cannot take";
    }
    if (keyword == "comment" || keyword == "obj_info")
    {
      continue;
    }
    if (keyword == "end_header")
    {
      if (!formatSeen)
      {
        return "the header has no format line";
      }
      return CheckPLYElements(elements);
    }
    if (keyword == "format")
    {
      std::string name, version;
      words >> name >> version;
      formatSeen = version == "1.0";
      format = name == "binary_little_endian" ? PLYFormat::LittleEndian
        : name == "binary_big_endian"         ? PLYFormat::BigEndian
                                              : PLYFormat::Ascii;
      if (!formatSeen || (format == PLYFormat::Ascii && name != "ascii"))
      {
        return where + "unknown format '" + Printable(name + " " + version) + "'";
      }
    }
    else if (keyword == "element")
    {
      PLYElement element;
      std::string count;
      double rows;
      if (!(words >> element.Name >> count) || !AsciiValue(count, true, rows) || rows < 0)
      {
        return where + "an element needs a name and a count of rows";
      }
      element.Rows = static_cast<uint64_t>(rows);
      elements.push_back(element);
    }
    else if (keyword == "property")
    {
      if (elements.empty())
      {
        return where + "a property before any element";
      }
      PLYProperty property;
      std::string type, count;
      words >> type;
      if (type == "list")
      {
        words >> count >> type;
        property.Count = FindPLYType(count);
        if (!property.Count || property.Count->Float)
        {
          return where + "a list's length must have an integer type, not '" + Printable(count) +
            "'";
        }
      }
      property.Type = FindPLYType(type);
      if (!property.Type || !(words >> property.Name))
      {
        return where + "unknown property type '" + Printable(type) + "'";
      }
      property.IsFaceIndex = property.Count && elements.back().Name == "face" &&
        (property.Name == "vertex_indices" || property.Name == "vertex_index");
      if (property.IsFaceIndex && property.Type->Float)
      {
        return where + "vertex indices must have an integer type";
      }
      elements.back().Properties.push_back(property);
    }
    else
    {
      return where + "unknown keyword '" + Printable(keyword) + "'";
    }
  }
  return "the header has no end_header line";
}
}

std::string CheckPLYFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return std::strerror(errno);
  }
  PLYFormat format = PLYFormat::Ascii;
  std::vector<PLYElement> elements;
  std::string problem = CheckPLYHeader(in, format, elements);
  if (!problem.empty() || format == PLYFormat::Ascii)
  {
    return problem.empty() ? CheckAsciiBody(in, elements) : problem;
  }
  const std::streamoff body = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(body);
  return CheckBinaryBody(
    in, static_cast<uint64_t>(size - body), format == PLYFormat::BigEndian, elements);
}
}
