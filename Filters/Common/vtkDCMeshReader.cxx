// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCMeshReader.h"

#include "vtkDCPolyDataConversion.h"

#include "densecorr/MeshValidation.h"
#include "densecorr/OBJReader.h"
#include "densecorr/OFFReader.h"
#include "densecorr/PLYReader.h"
#include "densecorr/STLReader.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <mutex>
#include <new>
#include <sstream>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkDCMeshReader);

namespace
{
std::string lowerExtension(const std::string& fileName)
{
  std::string extension = vtksys::SystemTools::GetFilenameLastExtension(fileName);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::string upper(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

/// A VTK message without VTK's "ERROR: In FILE, line N" line and its
/// "vtkClass (0x...): " prefix.
std::string cleanMessage(std::string message)
{
  if (message.rfind("ERROR: In ", 0) == 0 || message.rfind("Warning: In ", 0) == 0 ||
    message.rfind("Generic Warning: In ", 0) == 0)
  {
    const auto newline = message.find('\n');
    message.erase(0, newline == std::string::npos ? message.size() : newline + 1);
  }
  const auto prefix = message.find("): ");
  if (prefix != std::string::npos && message.rfind("vtk", 0) == 0 && message.find(" (0x") < prefix)
  {
    message.erase(0, prefix + 3);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
  {
    message.pop_back();
  }
  return message;
}

/// Collects the error and warning messages a VTK reader, its executive and
/// (for XML) its parser emit, so that they reach the user as one
/// densecorr::Error instead of VTK's console output and pipeline dump.
class ErrorCollector
{
public:
  explicit ErrorCollector(vtkAlgorithm* reader)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject* caller, unsigned long, void* clientData, void* callData)
      {
        auto* self = static_cast<ErrorCollector*>(clientData);
        // The executive's "returned failure for request" dump says nothing
        // the reader's own message does not: observed only to be silent.
        if (!callData || vtkExecutive::SafeDownCast(caller))
        {
          return;
        }
        const std::string message = cleanMessage(static_cast<const char*>(callData));
        if (!message.empty() && self->Messages.size() < 3 &&
          std::find(self->Messages.begin(), self->Messages.end(), message) == self->Messages.end())
        {
          self->Messages.push_back(message);
        }
      });
    reader->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    reader->AddObserver(vtkCommand::WarningEvent, this->Callback);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    reader->GetExecutive()->AddObserver(vtkCommand::WarningEvent, this->Callback);
    if (auto* xml = vtkXMLReader::SafeDownCast(reader))
    {
      xml->SetReaderErrorObserver(this->Callback);
      xml->SetParserErrorObserver(this->Callback);
    }
  }

  void add(const std::string& text)
  {
    const std::string message = cleanMessage(text);
    if (!message.empty() && this->Messages.size() < 3 &&
      std::find(this->Messages.begin(), this->Messages.end(), message) == this->Messages.end())
    {
      this->Messages.push_back(message);
    }
  }

  std::string joined() const
  {
    std::string text;
    for (const auto& message : this->Messages)
    {
      text += (text.empty() ? "" : "; ") + message;
    }
    return text;
  }

  std::vector<std::string> Messages;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

/// An output window that hands every message to a function: VTK's messages
/// without an object to observe (vtkGenericWarningMacro, as the legacy
/// reader's "Error reading ascii data") reach the error this way.
class vtkDCCapturingOutputWindow : public vtkOutputWindow
{
public:
  static vtkDCCapturingOutputWindow* New();
  vtkTypeMacro(vtkDCCapturingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (text && this->Sink)
    {
      this->Sink(text);
    }
  }
  std::function<void(const char*)> Sink;
};
vtkStandardNewMacro(vtkDCCapturingOutputWindow);

/// Installs a capturing output window for its lifetime (the output window is
/// process-wide: one capture at a time).
class OutputCapture
{
public:
  explicit OutputCapture(std::function<void(const char*)> sink)
    : Previous(vtkOutputWindow::GetInstance())
  {
    this->Window->Sink = std::move(sink);
    vtkOutputWindow::SetInstance(this->Window);
  }
  ~OutputCapture() { vtkOutputWindow::SetInstance(this->Previous); }
  OutputCapture(const OutputCapture&) = delete;
  OutputCapture& operator=(const OutputCapture&) = delete;

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkNew<vtkDCCapturingOutputWindow> Window;
};

std::string readWholeFile(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    throw densecorr::Error(fileName + ": cannot open file");
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

/// Whether count items of at least `bytes` bytes each fit in `available`.
bool fits(long long count, unsigned long long bytes, unsigned long long available)
{
  return count >= 0 && static_cast<unsigned long long>(count) <= available / bytes;
}

bool parseCount(const std::string& token, long long& value)
{
  if (token.empty() || token.size() > 19 ||
    token.find_first_not_of("-+0123456789") != std::string::npos)
  {
    return false;
  }
  try
  {
    value = std::stoll(token);
    return true;
  }
  catch (const std::exception&)
  {
    return false;
  }
}

unsigned long long legacyTypeSize(const std::string& type)
{
  const std::string t = upper(type);
  if (t == "DOUBLE" || t == "LONG" || t == "UNSIGNED_LONG" || t == "VTKTYPEINT64" ||
    t == "VTKTYPEUINT64" || t == "VTKIDTYPE")
  {
    return 8;
  }
  if (t == "FLOAT" || t == "INT" || t == "UNSIGNED_INT")
  {
    return 4;
  }
  if (t == "SHORT" || t == "UNSIGNED_SHORT")
  {
    return 2;
  }
  if (t == "CHAR" || t == "UNSIGNED_CHAR" || t == "SIGNED_CHAR" || t == "BIT")
  {
    return 1;
  }
  return 0;
}

/// Checks what a legacy .vtk file's text declares before VTK allocates from
/// it: a polydata dataset, and every count (points, cells, attributes, field
/// arrays) within what the file's size can hold.
/// Reads the integers of a legacy cell section from `data` at `position`:
/// ascii tokens, or big-endian binary values of `bytes` each (4 or 8).
class LegacyIntegers
{
public:
  LegacyIntegers(const std::string& data, std::size_t position, bool binary)
    : Data(data)
    , Position(position)
    , Binary(binary)
  {
  }

  /// The next value; false at the end of the data or on a non-integer.
  bool Next(int bytes, long long& value)
  {
    if (this->Binary)
    {
      if (this->Position + bytes > this->Data.size())
      {
        return false;
      }
      unsigned long long bits = 0;
      for (int b = 0; b < bytes; ++b)
      {
        bits = (bits << 8) | static_cast<unsigned char>(this->Data[this->Position++]);
      }
      value = bytes == 4 ? static_cast<long long>(static_cast<std::int32_t>(bits))
                         : static_cast<long long>(bits);
      return true;
    }
    this->SkipSpace();
    const char* begin = this->Data.c_str() + this->Position;
    char* end = nullptr;
    errno = 0;
    value = std::strtoll(begin, &end, 10);
    if (end == begin || errno == ERANGE)
    {
      return false;
    }
    this->Position += static_cast<std::size_t>(end - begin);
    return true;
  }

  /// The next word (an ascii keyword between binary blocks), or "".
  std::string Word()
  {
    this->SkipSpace();
    const std::size_t begin = this->Position;
    while (this->Position < this->Data.size() &&
      !std::isspace(static_cast<unsigned char>(this->Data[this->Position])))
    {
      ++this->Position;
    }
    return this->Data.substr(begin, this->Position - begin);
  }

  /// Past the end of the current line (binary blocks start on the next).
  void SkipLine()
  {
    const std::size_t newline = this->Data.find('\n', this->Position);
    this->Position = newline == std::string::npos ? this->Data.size() : newline + 1;
  }

  std::size_t Position;

private:
  void SkipSpace()
  {
    while (this->Position < this->Data.size() &&
      std::isspace(static_cast<unsigned char>(this->Data[this->Position])))
    {
      ++this->Position;
    }
  }
  const std::string& Data;
  bool Binary;
};

using Failure = std::function<void(const std::string&)>;

/// VTK 5.1's layout: `count` offsets, the last of which is `size`, then the
/// connectivity's `size` ids. `values` is at the OFFSETS keyword.
std::size_t checkOffsetCells(
  LegacyIntegers& values, long long count, long long size, const Failure& fail)
{
  const int bytes = upper(values.Word()) == "VTKTYPEINT32" ? 4 : 8;
  values.SkipLine();
  long long previous = 0;
  for (long long k = 0; k < count; ++k)
  {
    long long offset = 0;
    if (!values.Next(bytes, offset) || offset < previous || (k == 0 && offset != 0))
    {
      fail("has damaged cell offsets (offset " + std::to_string(k) + ")");
    }
    previous = offset;
  }
  if (count > 0 && previous != size)
  {
    fail("has offsets that end at " + std::to_string(previous) + ", not at the " +
      std::to_string(size) + " connectivity entries it declares");
  }
  if (upper(values.Word()) != "CONNECTIVITY")
  {
    fail("has no CONNECTIVITY array after its offsets");
  }
  const int connectivityBytes = upper(values.Word()) == "VTKTYPEINT32" ? 4 : 8;
  values.SkipLine();
  long long id = 0;
  for (long long k = 0; k < size; ++k)
  {
    if (!values.Next(connectivityBytes, id))
    {
      fail("ends before its " + std::to_string(size) + " connectivity entries");
    }
  }
  return values.Position;
}

/// The classic layout: count, ids, count, ids ...: `size` values in all.
std::size_t checkCountedCells(
  LegacyIntegers& values, long long count, long long size, const Failure& fail)
{
  long long used = 0;
  for (long long cell = 0; cell < count; ++cell)
  {
    long long corners = 0;
    if (!values.Next(4, corners) || corners < 0 || corners >= size - used)
    {
      fail("has a damaged cell " + std::to_string(cell) + " (a point count of " +
        std::to_string(corners) + " where " + std::to_string(size - used - 1) +
        " entries are left)");
    }
    for (long long k = 0; k < corners; ++k)
    {
      long long id = 0;
      if (!values.Next(4, id))
      {
        fail("ends inside cell " + std::to_string(cell));
      }
    }
    used += corners + 1;
  }
  if (used != size)
  {
    fail(
      "declares " + std::to_string(size) + " entries but its cells hold " + std::to_string(used));
  }
  return values.Position;
}

/// Checks a legacy cell section (VERTICES, POLYGONS, ...) before VTK reads
/// it: VTK trusts each cell's point count and read far past the section on
/// a damaged one (a SIGSEGV found by fuzzing). Handles the classic layout
/// and the 5.1 one (OFFSETS then CONNECTIVITY arrays). Returns where the
/// section ends.
std::size_t checkLegacyCells(const std::string& data, std::size_t start, bool binary,
  long long count, long long size, const Failure& fail)
{
  LegacyIntegers values(data, start, binary);
  const std::size_t keywordAt = values.Position;
  if (upper(values.Word()) == "OFFSETS")
  {
    return checkOffsetCells(values, count, size, fail);
  }
  values.Position = keywordAt;
  return checkCountedCells(values, count, size, fail);
}

/// Walks a legacy VTK file's sections as vtkPolyDataReader reads them,
/// token by token, binary blocks skipped by their exact size, and accepts
/// only what it understands: VTK trusts the file (a damaged cell count or
/// field block made it read past its data or dereference null: SIGSEGVs
/// found by fuzzing), so nothing it would misread reaches it.
class LegacyWalker
{
public:
  LegacyWalker(const std::string& fileName, const std::string& data, bool binary)
    : FileName(fileName)
    , Data(data)
    , Binary(binary)
  {
  }

  void Walk(std::size_t position)
  {
    this->Position = position;
    long long attributeCount = 0;
    for (std::string keyword = this->Section(); !keyword.empty(); keyword = this->Section())
    {
      keyword = upper(keyword);
      if (keyword == "POINTS")
      {
        const long long count = this->Count();
        this->Values(3, count, this->Type());
      }
      else if (keyword == "VERTICES" || keyword == "LINES" || keyword == "POLYGONS" ||
        keyword == "TRIANGLE_STRIPS")
      {
        const long long count = this->Count();
        const long long size = this->Count();
        if (this->Binary)
        {
          this->SkipLine();
        }
        this->Position = checkLegacyCells(this->Data, this->Position, this->Binary, count, size,
          [this](const std::string& why) { this->Fail(why); });
      }
      else if (keyword == "POINT_DATA" || keyword == "CELL_DATA")
      {
        attributeCount = this->Count();
      }
      else if (keyword == "FIELD")
      {
        this->Token(); // the field's name
        this->Field(this->Count());
      }
      else
      {
        this->Attribute(keyword, attributeCount);
      }
    }
  }

private:
  /// One attribute of POINT_DATA or CELL_DATA (`count` tuples).
  void Attribute(const std::string& keyword, long long count)
  {
    if (keyword == "SCALARS")
    {
      this->Token();
      const std::string type = this->Type();
      // An optional component count, then LOOKUP_TABLE name.
      std::string next = this->Token();
      long long components = 1;
      if (upper(next) != "LOOKUP_TABLE")
      {
        if (!parseCount(next, components) || components < 1 || components > 4)
        {
          this->Fail("has SCALARS with " + next.substr(0, 20) + " components (1 to 4)");
        }
        next = this->Token();
      }
      if (upper(next) != "LOOKUP_TABLE")
      {
        this->Fail("has SCALARS without a LOOKUP_TABLE line");
      }
      this->Token();
      this->Values(components, count, type);
    }
    else if (keyword == "COLOR_SCALARS")
    {
      this->Token();
      const long long components = this->Count();
      this->Values(components, count, this->Binary ? "unsigned_char" : "float");
    }
    else if (keyword == "LOOKUP_TABLE")
    {
      this->Token();
      this->Values(4, this->Count(), this->Binary ? "unsigned_char" : "float");
    }
    else if (keyword == "VECTORS" || keyword == "NORMALS" || keyword == "TENSORS" ||
      keyword == "TENSORS6" || keyword == "GLOBAL_IDS" || keyword == "PEDIGREE_IDS")
    {
      const bool ids = keyword == "GLOBAL_IDS" || keyword == "PEDIGREE_IDS";
      const long long components = keyword == "TENSORS" ? 9
        : keyword == "TENSORS6"                         ? 6
        : ids                                           ? 1
                                                        : 3;
      this->Token();
      this->Values(components, count, this->Type());
    }
    else if (keyword == "TEXTURE_COORDINATES")
    {
      this->Token();
      const long long dimension = this->Count();
      this->Values(dimension, count, this->Type());
    }
    else
    {
      this->Fail("holds '" + keyword.substr(0, 40) +
        "', which is not a section of a legacy POLYDATA file densecorr reads (POINTS, "
        "VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS, POINT_DATA, CELL_DATA, FIELD and the "
        "attributes SCALARS, COLOR_SCALARS, LOOKUP_TABLE, VECTORS, NORMALS, TENSORS, "
        "TEXTURE_COORDINATES, GLOBAL_IDS, PEDIGREE_IDS)");
    }
  }

  void Field(long long arrays)
  {
    for (long long a = 0; a < arrays; ++a)
    {
      this->Section(); // the array's name
      const long long components = this->Count();
      const long long tuples = this->Count();
      this->Values(components, tuples, this->Type());
    }
  }

  /// `components` x `tuples` values of `type`, and the METADATA block that
  /// VTK 9 may write after them.
  void Values(long long components, long long tuples, const std::string& type)
  {
    const unsigned long long size = legacyTypeSize(type);
    if (size == 0)
    {
      this->Fail("has values of type '" + type.substr(0, 20) +
        "', which densecorr does not read (numbers only)");
    }
    if (components < 0 || tuples < 0 ||
      (components > 0 && !fits(tuples, 1, this->Data.size() / components)))
    {
      this->Fail("promises more values than the file can hold");
    }
    const long long count = components * tuples;
    if (this->Binary)
    {
      this->SkipLine();
      const unsigned long long bytes = upper(type) == "BIT"
        ? (static_cast<unsigned long long>(count) + 7) / 8
        : static_cast<unsigned long long>(count) * size;
      if (bytes > this->Data.size() - this->Position)
      {
        this->Fail("ends inside its binary data");
      }
      this->Position += bytes;
    }
    else
    {
      for (long long k = 0; k < count; ++k)
      {
        const std::string value = this->Token();
        char* end = nullptr;
        std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0')
        {
          this->Fail(value.empty() ? "ends inside its data"
                                   : "has '" + value.substr(0, 20) + "' where a number belongs");
        }
      }
    }
    const std::size_t before = this->Position;
    if (upper(this->Token()) == "METADATA")
    {
      this->MetaData(components);
    }
    else
    {
      this->Position = before;
    }
  }

  /// A METADATA block, read line by line exactly as vtkDataReader reads it
  /// (COMPONENT_NAMES: a line per component; INFORMATION n: a NAME and a
  /// DATA line per key; a blank line ends it): a block read otherwise would
  /// leave VTK elsewhere in the file than this walk.
  void MetaData(long long components)
  {
    if (!this->Line().empty())
    {
      this->Fail("has more after METADATA on its line");
    }
    for (std::string line = this->Line(); !line.empty(); line = this->Line())
    {
      std::istringstream words(line);
      std::string keyword;
      long long count = 0;
      words >> keyword >> count;
      if (keyword == "COMPONENT_NAMES")
      {
        // A name per component; VTK writes none for unnamed ones, and a blank
        // line ends the names and the block.
        for (long long k = 0; k < components; ++k)
        {
          if (this->Line().empty())
          {
            return;
          }
        }
      }
      else if (keyword == "INFORMATION" && count >= 0 && fits(count, 2, this->Data.size()))
      {
        for (long long k = 0; k < count; ++k)
        {
          this->NonEmptyLines(1, "NAME");
          this->NonEmptyLines(1, "DATA");
        }
      }
      else
      {
        this->Fail("has '" + line.substr(0, 40) + "' in a METADATA block");
      }
    }
  }

  /// The next line, trimmed; only text of up to 255 characters, as
  /// vtkDataReader's line buffer holds.
  std::string Line()
  {
    if (this->Position >= this->Data.size())
    {
      this->Fail("ends inside a METADATA block");
    }
    const std::size_t newline = this->Data.find('\n', this->Position);
    const std::size_t end = newline == std::string::npos ? this->Data.size() : newline;
    std::string line = this->Data.substr(this->Position, end - this->Position);
    this->Position = newline == std::string::npos ? this->Data.size() : newline + 1;
    const bool text = std::all_of(line.begin(), line.end(),
      [](char c) { return static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\r'; });
    if (line.size() > 255 || !text)
    {
      this->Fail("has a METADATA line that is not a short text line");
    }
    const auto first = line.find_first_not_of(" \t\r");
    const auto last = line.find_last_not_of(" \t\r");
    return first == std::string::npos ? std::string() : line.substr(first, last - first + 1);
  }

  void NonEmptyLines(long long count, const std::string& keyword)
  {
    for (long long k = 0; k < count; ++k)
    {
      const std::string line = this->Line();
      if (line.empty() || line.compare(0, keyword.size(), keyword) != 0)
      {
        this->Fail("has a damaged METADATA block (expected " + keyword + ")");
      }
    }
  }

  std::string Token()
  {
    while (this->Position < this->Data.size() &&
      std::isspace(static_cast<unsigned char>(this->Data[this->Position])))
    {
      ++this->Position;
    }
    const std::size_t begin = this->Position;
    while (this->Position < this->Data.size() &&
      !std::isspace(static_cast<unsigned char>(this->Data[this->Position])))
    {
      ++this->Position;
    }
    return this->Data.substr(begin, this->Position - begin);
  }

  long long Count()
  {
    const std::string token = this->Token();
    long long value = 0;
    if (!parseCount(token, value) || value < 0)
    {
      this->Fail("has '" + token.substr(0, 20) + "' where a count belongs");
    }
    if (!fits(value, 1, this->Data.size()))
    {
      this->Fail("promises more than the " + std::to_string(this->Data.size()) +
        " bytes of the file can hold");
    }
    return value;
  }

  std::string Type() { return this->Token(); }

  void SkipLine()
  {
    const std::size_t newline = this->Data.find('\n', this->Position);
    this->Position = newline == std::string::npos ? this->Data.size() : newline + 1;
  }

  /// The next token, which starts a section (or a field array): messages
  /// quote its line.
  std::string Section()
  {
    const std::string token = this->Token();
    this->SectionStart = this->Position - token.size();
    return token;
  }

  [[noreturn]] void Fail(const std::string& why) const
  {
    const auto start = this->Data.begin() + static_cast<std::ptrdiff_t>(this->SectionStart);
    const std::size_t line = 1 + std::count(this->Data.begin(), start, '\n');
    const std::size_t end = std::min(this->Data.find('\n', this->SectionStart),
      std::min(this->Data.size(), this->SectionStart + 80));
    std::string text = this->Data.substr(this->SectionStart, end - this->SectionStart);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    {
      text.pop_back();
    }
    throw densecorr::Error(this->FileName + ":" + std::to_string(line) +
      ": damaged legacy VTK file: '" + text + "' " + why);
  }

  const std::string& FileName;
  const std::string& Data;
  bool Binary;
  std::size_t Position = 0;
  std::size_t SectionStart = 0;
};

void checkLegacyHeader(const std::string& fileName, const std::string& data)
{
  std::istringstream lines(data);
  std::string line;
  std::getline(lines, line);
  if (line.rfind("# vtk DataFile Version", 0) != 0)
  {
    throw densecorr::Error(
      fileName + ": not a legacy VTK file (its first line is not '# vtk DataFile Version ...')");
  }
  std::getline(lines, line); // the title
  std::string mode;
  std::getline(lines, line);
  std::istringstream(line) >> mode;
  mode = upper(mode);
  if (mode != "ASCII" && mode != "BINARY")
  {
    throw densecorr::Error(fileName +
      ": the third line of a legacy VTK file must say ASCII or BINARY, not '" + line.substr(0, 80) +
      "'");
  }
  std::string dataset;
  while (dataset.find_first_not_of(" \t\r") == std::string::npos && std::getline(lines, dataset))
  {
  }
  std::istringstream words(dataset);
  std::string keyword, type;
  words >> keyword >> type;
  if (upper(keyword) != "DATASET")
  {
    throw densecorr::Error(fileName +
      ":4: expected 'DATASET POLYDATA' in the legacy VTK header, found '" + dataset.substr(0, 80) +
      "'");
  }
  if (upper(type) != "POLYDATA")
  {
    throw densecorr::Error(fileName + ": holds a legacy VTK DATASET " +
      (type.empty() ? std::string("(none)") : type) + "; densecorr reads only POLYDATA meshes");
  }
  const std::streamoff body = lines.tellg();
  LegacyWalker(fileName, data, mode == "BINARY")
    .Walk(body < 0 ? data.size() : static_cast<std::size_t>(body));
}

/// The sum of every XML attribute `name="N"` in `data`; -1 if one is not a
/// non-negative integer.
long long sumOfAttribute(const std::string& data, const std::string& name)
{
  const std::string key = name + "=\"";
  long long sum = 0;
  for (auto at = data.find(key); at != std::string::npos; at = data.find(key, at + 1))
  {
    // Only whole attribute names: "NumberOfPoints", not "XNumberOfPoints".
    if (at > 0 && std::isalnum(static_cast<unsigned char>(data[at - 1])))
    {
      continue;
    }
    const auto begin = at + key.size();
    const auto end = data.find('"', begin);
    long long value = 0;
    if (end == std::string::npos || !parseCount(data.substr(begin, end - begin), value) ||
      value < 0 || sum > (1ll << 62) - value)
    {
      return -1;
    }
    sum += value;
  }
  return sum;
}

/// Checks a .vtp's declared sizes against the file's before VTK allocates
/// arrays of those sizes: uncompressed, a value takes at least a byte;
/// compressed, zlib cannot shrink data more than about 1032 times.
void checkXMLCounts(const std::string& fileName, const std::string& data)
{
  const auto root = data.find("<VTKFile");
  if (root == std::string::npos)
  {
    throw densecorr::Error(fileName + ": not a VTK XML file (no <VTKFile> element)");
  }
  const auto typeAt = data.find("type=\"", root);
  if (typeAt != std::string::npos && data.compare(typeAt + 6, 9, "PolyData\"") != 0 &&
    typeAt < data.find('>', root))
  {
    throw densecorr::Error(fileName + ": holds VTK XML type '" +
      data.substr(typeAt + 6, std::min<std::size_t>(data.find('"', typeAt + 6) - typeAt - 6, 40)) +
      "'; densecorr reads only PolyData (.vtp) meshes");
  }
  const bool compressed = data.find("compressor=\"", root) != std::string::npos;
  const unsigned long long budget =
    static_cast<unsigned long long>(data.size()) * (compressed ? 1100ull : 1ull);
  const long long points = sumOfAttribute(data, "NumberOfPoints");
  long long cells = 0;
  for (const char* name : {"NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys"})
  {
    const long long count = sumOfAttribute(data, name);
    cells = count < 0 || cells < 0 ? -1 : cells + count;
  }
  const long long tuples = sumOfAttribute(data, "NumberOfTuples");
  const auto fail = [&](const std::string& what)
  {
    throw densecorr::Error(fileName + ": damaged VTK XML file: " + what + " more than the " +
      std::to_string(data.size()) + " bytes of the file can hold");
  };
  if (!fits(points, 3, budget))
  {
    fail("NumberOfPoints=\"...\" promises");
  }
  if (!fits(cells, 1, budget))
  {
    fail("the NumberOf{Verts,Lines,Strips,Polys} attributes promise");
  }
  if (!fits(tuples, 1, budget))
  {
    fail("NumberOfTuples=\"...\" promises");
  }
  // Every array has as many tuples as points or cells: its components too are bounded.
  const std::string key = "NumberOfComponents=\"";
  const long long elements = std::max({points, cells, 1ll});
  for (auto at = data.find(key); at != std::string::npos; at = data.find(key, at + 1))
  {
    long long components = 0;
    const auto begin = at + key.size();
    const auto end = data.find('"', begin);
    if (end == std::string::npos || !parseCount(data.substr(begin, end - begin), components) ||
      !fits(components, 1, budget / static_cast<unsigned long long>(elements)))
    {
      fail("NumberOfComponents=\"...\" promises");
    }
  }
}

vtkSmartPointer<vtkAlgorithm> vtkReaderFor(const std::string& extension, const char* fileName)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".vtp")
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    xml->SetFileName(fileName);
    reader = xml;
  }
  else if (extension == ".vtk")
  {
    auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
    legacy->SetFileName(fileName);
    reader = legacy;
  }
  return reader;
}

/// Every cell's point ids in range and every coordinate finite, checked
/// before anything indexes points through cells (even with Validate off).
void checkIndicesAndCoordinates(vtkPolyData* mesh, const std::string& fileName)
{
  const vtkIdType pointCount = mesh->GetNumberOfPoints();
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    for (double value : x)
    {
      if (!std::isfinite(value))
      {
        throw densecorr::Error(fileName + ": vertex " + std::to_string(i) +
          " has a non-finite coordinate (" +
          (std::isnan(value) ? "nan"
              : value > 0    ? "inf"
                             : "-inf") +
          ")");
      }
    }
  }
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType cell = 0;
  vtkIdType size;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(size, ids); ++cell)
  {
    for (vtkIdType k = 0; k < size; ++k)
    {
      if (ids[k] < 0 || ids[k] >= pointCount)
      {
        throw densecorr::Error(fileName + ": face " + std::to_string(cell) + " refers to vertex " +
          std::to_string(ids[k]) + " of " + std::to_string(pointCount));
      }
    }
  }
}

vtkSmartPointer<vtkPolyData> readWithVTK(const std::string& fileName, const std::string& extension)
{
  const std::string contents = readWholeFile(fileName);
  if (extension == ".vtk")
  {
    checkLegacyHeader(fileName, contents);
  }
  else
  {
    checkXMLCounts(fileName, contents);
  }
  const bool appendedMode = contents.find("format=\"appended\"") != std::string::npos;
  auto reader = vtkReaderFor(extension, fileName.c_str());
  ErrorCollector errors(reader);
  {
    // The output window is process-wide: two reads side by side (densecorr
    // map reads its meshes so) would restore each other's capture.
    static std::mutex captureMutex;
    const std::lock_guard<std::mutex> lock(captureMutex);
    OutputCapture capture([&errors](const char* text) { errors.add(text); });
    reader->Update();
  }
  auto* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  const bool appendedXML =
    extension == ".vtp" && (!output || output->GetNumberOfPoints() == 0) && appendedMode;
  const std::string messages = errors.joined();
  if (!messages.empty() || !output || appendedXML)
  {
    std::string message = fileName + ": could not be read";
    if (!messages.empty())
    {
      message += " (" + messages + ")";
    }
    if (appendedXML || messages.find("not well-formed") != std::string::npos)
    {
      message += ". XML files written in appended mode (VTK's default) cannot be read by this "
                 "VTK; write it again in binary (inline) or ascii data mode, e.g. in ParaView "
                 "'Save Data' with Data Mode 'Binary', or from Python with "
                 "writer.SetDataModeToBinary()";
    }
    throw densecorr::Error(message);
  }
  vtkSmartPointer<vtkPolyData> mesh = output;
  return mesh;
}

/// An .obj file's mesh with its texture coordinates as point TCoords where
/// its faces give each vertex one, or else the reason they do not in field
/// data: only a user who asks for them needs to hear it.
vtkSmartPointer<vtkPolyData> readTexturedOBJ(const std::string& fileName)
{
  const densecorr::TexturedOBJ obj = densecorr::readTexturedOBJ(fileName);
  vtkSmartPointer<vtkPolyData> mesh = densecorr::vtk::toPolyData(obj.mesh);
  const auto& uv = obj.textureCoordinates.perVertex;
  if (uv.rows() > 0)
  {
    vtkNew<vtkDoubleArray> tcoords;
    tcoords->SetName("TCoords");
    tcoords->SetNumberOfComponents(2);
    tcoords->SetNumberOfTuples(uv.rows());
    for (Eigen::Index i = 0; i < uv.rows(); ++i)
    {
      const double tuple[2] = {uv(i, 0), uv(i, 1)};
      tcoords->SetTypedTuple(i, tuple);
    }
    mesh->GetPointData()->SetTCoords(tcoords);
  }
  else if (!obj.textureCoordinates.problem.empty())
  {
    vtkNew<vtkStringArray> problem;
    problem->SetName(vtkDCMeshReader::GetTextureCoordinatesProblemName());
    problem->InsertNextValue(obj.textureCoordinates.problem);
    mesh->GetFieldData()->AddArray(problem);
  }
  return mesh;
}

/// The mesh of a file densecorr reads itself, as vtkPolyData.
vtkSmartPointer<vtkPolyData> readWithCore(const std::string& fileName, const std::string& extension)
{
  if (extension == ".off")
  {
    return densecorr::vtk::toPolyData(densecorr::readOFF(fileName));
  }
  if (extension == ".ply")
  {
    return densecorr::vtk::toPolyData(densecorr::readPLY(fileName));
  }
  if (extension == ".stl")
  {
    return densecorr::vtk::toPolyData(densecorr::readSTL(fileName));
  }
  return readTexturedOBJ(fileName);
}

bool readByCore(const std::string& extension)
{
  return extension == ".off" || extension == ".ply" || extension == ".stl" || extension == ".obj";
}
} // namespace

vtkDCMeshReader::vtkDCMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkDCMeshReader::~vtkDCMeshReader()
{
  this->SetFileName(nullptr);
}

const char* vtkDCMeshReader::GetTextureCoordinatesProblemName()
{
  return "TextureCoordinatesProblem";
}

bool vtkDCMeshReader::CanReadFile(const char* fileName)
{
  const std::string extension = lowerExtension(fileName ? fileName : "");
  return readByCore(extension) || extension == ".vtp" || extension == ".vtk";
}

void vtkDCMeshReader::ExecuteData(vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ValidationSummary.clear();
  if (!this->FileName || !*this->FileName)
  {
    throw densecorr::Error("vtkDCMeshReader: no FileName given");
  }
  const std::string fileName = this->FileName;
  if (vtksys::SystemTools::FileIsDirectory(fileName))
  {
    throw densecorr::Error(fileName + ": is a directory, not a mesh file");
  }
  if (!vtksys::SystemTools::FileExists(fileName, true))
  {
    throw densecorr::Error(fileName + ": no such file");
  }
  const std::string extension = lowerExtension(fileName);
  if (!CanReadFile(fileName.c_str()))
  {
    throw densecorr::Error(fileName + ": unknown mesh format '" + extension +
      "' (densecorr reads .vtp, .vtk, .ply, .obj, .stl and .off)");
  }
  if (vtksys::SystemTools::FileLength(fileName) == 0)
  {
    throw densecorr::Error(fileName + ": is empty");
  }
  vtkSmartPointer<vtkPolyData> mesh;
  try
  {
    if (readByCore(extension))
    {
      mesh = readWithCore(fileName, extension);
    }
    else
    {
      mesh = densecorr::vtk::triangulateInOrder(readWithVTK(fileName, extension));
      checkIndicesAndCoordinates(mesh, fileName);
    }
  }
  catch (const std::bad_alloc&)
  {
    throw densecorr::Error(fileName +
      ": out of memory while reading it (is the file damaged, or "
      "larger than this machine can hold?)");
  }
  catch (const std::length_error&)
  {
    throw densecorr::Error(
      fileName + ": out of memory while reading it (a size in the file is too large)");
  }
  if (this->Validate)
  {
    const auto triangles = densecorr::vtk::toTriangleMesh(mesh, fileName);
    const auto report = densecorr::requireUsableMesh(triangles, fileName);
    this->ValidationSummary = report.summary();
    if (report.unreferencedPoints > 0 || report.components > 1)
    {
      this->Warn(fileName + ": " + this->ValidationSummary);
    }
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(mesh);
}

void vtkDCMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Validate: " << (this->Validate ? "on" : "off") << "\n";
}
