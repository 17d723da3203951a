// SPDX-License-Identifier: GPL-3.0-or-later
// Per-mesh landmark files (MarkupsLandmarks.h): 3D Slicer's markups JSON and
// .fcsv point lists, and plain CSV tables, read into labelled points in the
// mesh's coordinates.
#include "densecorr/MarkupsLandmarks.h"

#include "LandmarkFormat.h"
#include "LandmarkJson.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <unordered_map>

namespace densecorr
{

const char* const meshLandmarkEndings =
  ".mrk.json (3D Slicer markups), .fcsv (3D Slicer's older point lists) or .csv";

namespace
{
using Json = nlohmann::json;

using detail::fail;
using detail::inQuotes;
using detail::shortText;

/// The two patient coordinate systems of 3D Slicer's files. A mesh file
/// states none; densecorr takes meshes as LPS, the system 3D Slicer saves
/// models in (since 4.11), so that an LPS position is a mesh position as it is.
enum class Frame
{
  LPS,
  RAS
};

Eigen::Vector3d inMeshCoordinates(const Eigen::Vector3d& position, Frame frame)
{
  // RAS and LPS differ by a half turn about the superior (third) axis.
  return frame == Frame::LPS ? position
                             : Eigen::Vector3d(-position.x(), -position.y(), position.z());
}

/// Collects the points of one file, each label once.
class PointCollector
{
public:
  explicit PointCollector(const std::string& fileName) { landmarks_.fileName = fileName; }

  const std::string& fileName() const { return landmarks_.fileName; }
  MeshLandmarks& landmarks() { return landmarks_; }

  /// Adds a point (in mesh coordinates) and returns its index.
  int add(const std::string& label, const Eigen::Vector3d& position, const std::string& where)
  {
    if (label.empty())
    {
      fail(fileName(), where, "has no label: the two meshes' landmarks are matched by label");
    }
    const int index = static_cast<int>(landmarks_.points.size());
    const auto [earlier, isNew] = indexOfLabel_.emplace(label, index);
    if (!isNew)
    {
      fail(fileName(), where + " (" + inQuotes(label) + ")",
        "the label " + inQuotes(label) + " is repeated (" +
          landmarks_.points[earlier->second].where +
          " has it too): labels must be unique within a file");
    }
    landmarks_.points.push_back({label, position, where});
    return index;
  }

  /// The index of the point labelled `label`, or -1.
  int find(const std::string& label) const
  {
    const auto found = indexOfLabel_.find(label);
    return found == indexOfLabel_.end() ? -1 : found->second;
  }

  /// The landmarks read, of which there must be at least one.
  MeshLandmarks take()
  {
    if (landmarks_.points.empty())
    {
      fail(fileName(), "", "holds no landmark");
    }
    return std::move(landmarks_);
  }

private:
  MeshLandmarks landmarks_;
  std::unordered_map<std::string, int> indexOfLabel_;
};

// ---- 3D Slicer markups JSON ----------------------------------------------

Frame markupFrame(const Json& markup, const std::string& fileName, const std::string& where)
{
  const auto system = markup.find("coordinateSystem");
  // 3D Slicer's reader, like its markups schema, takes a markup that names
  // no coordinate system as LPS.
  if (system == markup.end() || *system == "LPS")
  {
    return Frame::LPS;
  }
  if (*system == "RAS")
  {
    return Frame::RAS;
  }
  fail(fileName, where,
    "\"coordinateSystem\" is " + shortText(*system) + ", expected \"LPS\" or \"RAS\"");
}

/// A control point as the file gives it, not yet a landmark.
struct ControlPoint
{
  std::string label;
  /// In mesh coordinates.
  Eigen::Vector3d position;
  std::string where;
};

ControlPoint parseControlPoint(
  const Json& point, const std::string& where, Frame frame, const PointCollector& points)
{
  const std::string& fileName = points.fileName();
  if (!point.is_object())
  {
    fail(fileName, where,
      "expected an object with \"label\" and \"position\", got " + shortText(point));
  }
  const auto label = point.find("label");
  if (label == point.end() || !label->is_string())
  {
    fail(fileName, where,
      label == point.end() ? "has no \"label\": the two meshes' landmarks are matched by label"
                           : "\"label\" must be a string, got " + shortText(*label));
  }
  const std::string& name = label->get_ref<const std::string&>();
  const std::string labelled = name.empty() ? where : where + " (" + inQuotes(name) + ")";
  const auto status = point.find("positionStatus");
  if (status != point.end() && *status != "defined")
  {
    fail(fileName, labelled,
      "\"positionStatus\" is " + shortText(*status) +
        ": only a placed point (\"defined\") can be a landmark");
  }
  const auto position = point.find("position");
  const bool valid = position != point.end() && position->is_array() && position->size() == 3 &&
    std::all_of(position->begin(), position->end(), [](const Json& x) { return x.is_number(); });
  if (!valid)
  {
    fail(fileName, labelled,
      "\"position\" must be an array of 3 numbers, got " +
        (position == point.end() ? std::string("none") : shortText(*position)));
  }
  // Finite: JSON has no NaN or infinity, and the parser rejects numbers
  // that overflow a double.
  const Eigen::Vector3d given(
    (*position)[0].get<double>(), (*position)[1].get<double>(), (*position)[2].get<double>());
  return {name, inMeshCoordinates(given, frame), where};
}

/// The first control point of an open curve ("Curve"): the landmark it
/// starts at, which is (by its label) a point of a closed curve or of an
/// earlier open curve, in whichever markup that one comes.
struct CurveStart
{
  std::size_t curve;
  ControlPoint point;
};

/// How messages name markup `index`: by its name when it has one.
std::string markupWhere(const Json& markup, std::size_t index)
{
  if (markup.is_object())
  {
    const auto name = markup.find("name");
    if (name != markup.end() && name->is_string() && !name->get<std::string>().empty())
    {
      return "markup " + inQuotes(name->get<std::string>());
    }
  }
  return "markup " + std::to_string(index);
}

void readMarkup(const Json& markup, const std::string& where, PointCollector& points,
  std::vector<CurveStart>& starts)
{
  const std::string& fileName = points.fileName();
  if (!markup.is_object())
  {
    fail(fileName, where, "expected an object, got " + shortText(markup));
  }
  const auto type = markup.find("type");
  const bool isClosed = type != markup.end() && *type == "ClosedCurve";
  const bool isOpen = type != markup.end() && *type == "Curve";
  if (type == markup.end() || (!isClosed && !isOpen && *type != "Fiducial"))
  {
    fail(fileName, where,
      (type == markup.end() ? std::string("has no \"type\"") : "\"type\" is " + shortText(*type)) +
        ": densecorr reads point lists (\"Fiducial\"), closed curves (\"ClosedCurve\") and open "
        "curves (\"Curve\")");
  }
  const Frame frame = markupFrame(markup, fileName, where);
  std::vector<int> indices;
  const auto controlPoints = markup.find("controlPoints");
  if (controlPoints != markup.end())
  {
    if (!controlPoints->is_array())
    {
      fail(fileName, where, "\"controlPoints\" must be an array, got " + shortText(*controlPoints));
    }
    for (std::size_t k = 0; k < controlPoints->size(); ++k)
    {
      ControlPoint point = parseControlPoint(
        (*controlPoints)[k], where + ", control point " + std::to_string(k), frame, points);
      if (isOpen && k == 0)
      {
        // Its label is a landmark of another markup, perhaps a later one:
        // placed once all are read.
        starts.push_back({points.landmarks().openCurves.size(), std::move(point)});
        indices.push_back(-1);
        continue;
      }
      indices.push_back(points.add(point.label, point.position, point.where));
    }
  }
  if (isClosed && indices.size() < 3)
  {
    fail(fileName, where,
      "is a closed curve of " + std::to_string(indices.size()) +
        " control points, a closed path needs at least 3");
  }
  if (isClosed)
  {
    points.landmarks().closedCurves.push_back({indices, where});
  }
  if (isOpen)
  {
    points.landmarks().openCurves.push_back({indices, where});
  }
}

/// Each open curve's first point: the landmark of that label, or (when no
/// markup has it) a new one, which the open paths' rules then reject.
void placeCurveStarts(const std::vector<CurveStart>& starts, PointCollector& points)
{
  for (const CurveStart& start : starts)
  {
    const int known = points.find(start.point.label);
    points.landmarks().openCurves[start.curve].points[0] =
      known >= 0 ? known : points.add(start.point.label, start.point.position, start.point.where);
  }
}

/// The rules of open paths (checkOpenPaths) on one mesh's curves.
void checkOpenCurves(const MeshLandmarks& landmarks)
{
  const auto indicesOf = [](const std::vector<MeshLandmarks::Curve>& curves)
  {
    std::vector<std::vector<int>> paths;
    for (const MeshLandmarks::Curve& curve : curves)
    {
      paths.push_back(curve.points);
    }
    return paths;
  };
  std::vector<std::string> labels;
  for (const MeshLandmarks::Point& point : landmarks.points)
  {
    labels.push_back(point.label);
  }
  std::vector<std::string> where;
  for (const MeshLandmarks::OpenCurve& curve : landmarks.openCurves)
  {
    where.push_back(curve.where);
  }
  checkOpenPaths(indicesOf(landmarks.closedCurves), indicesOf(landmarks.openCurves), labels,
    landmarks.fileName, where);
}

MeshLandmarks parseMarkups(const std::string& text, const std::string& fileName)
{
  const Json document = detail::parseJson(text, fileName);
  const auto markups = document.is_object() ? document.find("markups") : document.end();
  if (markups == document.end() || !markups->is_array())
  {
    fail(fileName, "",
      "not a 3D Slicer markups file: expected a JSON object with a \"markups\" array");
  }
  PointCollector points(fileName);
  std::vector<CurveStart> starts;
  for (std::size_t i = 0; i < markups->size(); ++i)
  {
    readMarkup((*markups)[i], markupWhere((*markups)[i], i), points, starts);
  }
  placeCurveStarts(starts, points);
  MeshLandmarks landmarks = points.take();
  checkOpenCurves(landmarks);
  return landmarks;
}

// ---- Rows of comma-separated values (.fcsv, .csv) ------------------------

struct TextLine
{
  int number;
  std::string text;
};

std::string trimmed(const std::string& text)
{
  const std::size_t begin = text.find_first_not_of(" \t");
  return begin == std::string::npos ? std::string()
                                    : text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

/// The lines of `text` that hold more than blanks, numbered from 1, without
/// their line ends (CR LF too) or a UTF-8 byte order mark.
std::vector<TextLine> nonBlankLines(const std::string& text)
{
  std::vector<TextLine> lines;
  std::size_t begin = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  for (int number = 1; begin <= text.size(); ++number)
  {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    std::string line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    if (!trimmed(line).empty())
    {
      lines.push_back({number, line});
    }
    begin = end + 1;
  }
  return lines;
}

std::string lineWhere(const TextLine& line)
{
  return "line " + std::to_string(line.number);
}

/// The field in double quotes that starts at text[i] (a quote): "" in it
/// stands for one quote. Moves i past the closing quote.
std::string quotedField(
  const TextLine& line, std::size_t& i, std::size_t field, const std::string& fileName)
{
  std::string value;
  for (++i;; ++i)
  {
    if (i >= line.text.size())
    {
      fail(fileName, lineWhere(line),
        "field " + std::to_string(field + 1) + " opens a quote that is not closed");
    }
    if (line.text[i] == '"' && line.text.compare(i, 2, "\"\"") != 0)
    {
      ++i;
      return value;
    }
    value += line.text[i];
    i += line.text[i] == '"' ? 1 : 0;
  }
}

/// The comma-separated fields of a row, without surrounding blanks; a field
/// in double quotes may hold commas (as 3D Slicer quotes labels).
std::vector<std::string> splitRow(const TextLine& line, const std::string& fileName)
{
  const std::string& text = line.text;
  std::vector<std::string> fields;
  for (std::size_t i = 0;; ++i)
  {
    i = std::min(text.find_first_not_of(" \t", i), text.size());
    if (i < text.size() && text[i] == '"')
    {
      fields.push_back(quotedField(line, i, fields.size(), fileName));
      i = std::min(text.find_first_not_of(" \t", i), text.size());
      if (i < text.size() && text[i] != ',')
      {
        fail(fileName, lineWhere(line),
          "field " + std::to_string(fields.size()) + " has text after its closing quote");
      }
    }
    else
    {
      const std::size_t comma = std::min(text.find(',', i), text.size());
      fields.push_back(trimmed(text.substr(i, comma - i)));
      i = comma;
    }
    if (i >= text.size())
    {
      return fields;
    }
  }
}

/// A field that holds a coordinate, as a finite number.
double coordinate(const std::string& field, const std::string& fileName, const std::string& where,
  const std::string& column)
{
  const char* begin = field.data();
  const char* end = begin + field.size();
  begin += field.compare(0, 1, "+") == 0 ? 1 : 0;
  double value = 0.0;
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (field.empty() || error != std::errc() || stop != end)
  {
    fail(fileName, where,
      column + " is " + inQuotes(field) +
        (error == std::errc::result_out_of_range ? ", out of the range of a double"
                                                 : ", not a number"));
  }
  if (!std::isfinite(value))
  {
    fail(fileName, where, column + " is " + inQuotes(field) + ": coordinates must be finite");
  }
  return value;
}

/// The position in fields[columns[0..2]] of a row.
Eigen::Vector3d rowPosition(const std::vector<std::string>& fields,
  const std::array<std::size_t, 3>& columns, const std::array<std::string, 3>& names,
  const std::string& fileName, const std::string& where)
{
  Eigen::Vector3d position;
  for (int k = 0; k < 3; ++k)
  {
    position[k] = coordinate(fields[columns[k]], fileName, where, names[k]);
  }
  return position;
}

std::string labelledWhere(const TextLine& line, const std::string& label)
{
  return label.empty() ? lineWhere(line) : lineWhere(line) + " (" + inQuotes(label) + ")";
}

// ---- 3D Slicer's .fcsv ------------------------------------------------------

/// Reads a `# CoordinateSystem = ...` line into `frame`; other comment
/// lines (the version, the columns) say nothing densecorr needs.
void readFcsvComment(const TextLine& line, const std::string& fileName, std::optional<Frame>& frame)
{
  const std::size_t equals = line.text.find('=');
  if (equals == std::string::npos || trimmed(line.text.substr(1, equals - 1)) != "CoordinateSystem")
  {
    return;
  }
  const std::string value = trimmed(line.text.substr(equals + 1));
  // Files of older 3D Slicer versions give the system's number.
  const bool lps = value == "LPS" || value == "1";
  if (!lps && value != "RAS" && value != "0")
  {
    fail(fileName, lineWhere(line),
      "the coordinate system is " + inQuotes(value) +
        ", expected LPS or RAS (or, in older files, 1 for LPS and 0 for RAS)");
  }
  const Frame given = lps ? Frame::LPS : Frame::RAS;
  if (frame && *frame != given)
  {
    fail(fileName, lineWhere(line), "a second coordinate system, other than the first");
  }
  frame = given;
}

MeshLandmarks parseFcsv(const std::string& text, const std::string& fileName)
{
  // id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID; 3D Slicer
  // 5 appends columns of its own, which say nothing densecorr needs.
  constexpr std::size_t labelColumn = 11;
  std::optional<Frame> frame;
  std::vector<TextLine> rows;
  for (TextLine& line : nonBlankLines(text))
  {
    if (line.text[0] == '#')
    {
      readFcsvComment(line, fileName, frame);
    }
    else
    {
      rows.push_back(std::move(line));
    }
  }
  if (!frame)
  {
    fail(fileName, "",
      "has no \"# CoordinateSystem = LPS\" (or RAS) line: without it, LPS positions cannot be "
      "told from RAS ones");
  }
  PointCollector points(fileName);
  for (const TextLine& row : rows)
  {
    const std::vector<std::string> fields = splitRow(row, fileName);
    if (fields.size() <= labelColumn)
    {
      fail(fileName, lineWhere(row),
        "has " + std::to_string(fields.size()) +
          " columns, expected at least 12: id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label");
    }
    const std::string& label = fields[labelColumn];
    const Eigen::Vector3d given =
      rowPosition(fields, {1, 2, 3}, {"x", "y", "z"}, fileName, labelledWhere(row, label));
    points.add(label, inMeshCoordinates(given, *frame), lineWhere(row));
  }
  return points.take();
}

// ---- CSV -------------------------------------------------------------------

/// Where a CSV table keeps what densecorr reads.
struct CsvColumns
{
  std::size_t count = 0;
  std::size_t name = 0;
  std::array<std::size_t, 3> position{};
  std::array<std::string, 3> positionNames;
  Frame frame = Frame::LPS;
  /// 3D Slicer's export marks points never placed; none when absent.
  std::optional<std::size_t> defined;
};

CsvColumns readCsvHeader(const TextLine& header, const std::string& fileName)
{
  std::vector<std::string> names = splitRow(header, fileName);
  for (std::string& name : names)
  {
    std::transform(name.begin(), name.end(), name.begin(),
      [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  }
  const auto column = [&](const std::string& name) -> std::optional<std::size_t>
  {
    const auto found = std::find(names.begin(), names.end(), name);
    return found == names.end() ? std::nullopt : std::optional<std::size_t>(found - names.begin());
  };
  // x, y, z are mesh coordinates; 3D Slicer's own table export names its
  // columns by the coordinate system, l, p, s or r, a, s.
  const std::pair<std::array<std::string, 3>, Frame> systems[] = {
    {{"x", "y", "z"}, Frame::LPS}, {{"l", "p", "s"}, Frame::LPS}, {{"r", "a", "s"}, Frame::RAS}};
  CsvColumns columns;
  columns.count = names.size();
  const auto name = column("name") ? column("name") : column("label");
  bool found = false;
  for (const auto& [axes, frame] : systems)
  {
    if (!found && column(axes[0]) && column(axes[1]) && column(axes[2]))
    {
      columns.position = {*column(axes[0]), *column(axes[1]), *column(axes[2])};
      columns.positionNames = axes;
      columns.frame = frame;
      found = true;
    }
  }
  if (!name || !found)
  {
    fail(fileName, lineWhere(header),
      "expected a header naming the columns name (or label), x, y and z, got " +
        inQuotes(header.text));
  }
  columns.name = *name;
  columns.defined = column("defined");
  return columns;
}

MeshLandmarks parseCsv(const std::string& text, const std::string& fileName)
{
  const std::vector<TextLine> lines = nonBlankLines(text);
  if (lines.empty())
  {
    fail(fileName, "", "is empty: expected a header name,x,y,z and a row per landmark");
  }
  const CsvColumns columns = readCsvHeader(lines[0], fileName);
  PointCollector points(fileName);
  for (std::size_t r = 1; r < lines.size(); ++r)
  {
    const TextLine& row = lines[r];
    const std::vector<std::string> fields = splitRow(row, fileName);
    if (fields.size() != columns.count)
    {
      fail(fileName, lineWhere(row),
        "has " + std::to_string(fields.size()) + " columns, the header (" + lineWhere(lines[0]) +
          ") has " + std::to_string(columns.count));
    }
    const std::string& label = fields[columns.name];
    const std::string where = labelledWhere(row, label);
    if (columns.defined && (fields[*columns.defined] == "0" || fields[*columns.defined] == "false"))
    {
      fail(fileName, where, "is not placed (defined is 0): only a placed point can be a landmark");
    }
    const Eigen::Vector3d given =
      rowPosition(fields, columns.position, columns.positionNames, fileName, where);
    points.add(label, inMeshCoordinates(given, columns.frame), lineWhere(row));
  }
  return points.take();
}

} // namespace

std::optional<MeshLandmarkFormat> meshLandmarkFormatOf(const std::string& fileName)
{
  std::string name = fileName;
  std::transform(name.begin(), name.end(), name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto endsWith = [&](const std::string& ending)
  {
    return name.size() >= ending.size() &&
      name.compare(name.size() - ending.size(), ending.size(), ending) == 0;
  };
  if (endsWith(".mrk.json"))
  {
    return MeshLandmarkFormat::SlicerMarkups;
  }
  if (endsWith(".fcsv"))
  {
    return MeshLandmarkFormat::SlicerFcsv;
  }
  if (endsWith(".csv"))
  {
    return MeshLandmarkFormat::Csv;
  }
  return std::nullopt;
}

MeshLandmarks parseMeshLandmarks(
  const std::string& text, MeshLandmarkFormat format, const std::string& fileName)
{
  switch (format)
  {
    case MeshLandmarkFormat::SlicerMarkups:
      return parseMarkups(text, fileName);
    case MeshLandmarkFormat::SlicerFcsv:
      return parseFcsv(text, fileName);
    case MeshLandmarkFormat::Csv:
      break;
  }
  return parseCsv(text, fileName);
}

namespace
{
Json controlPoints(const MeshLandmarks& landmarks, const std::vector<int>& points)
{
  Json list = Json::array();
  for (const int i : points)
  {
    const MeshLandmarks::Point& point = landmarks.points[i];
    list.push_back({{"id", std::to_string(i + 1)}, {"label", point.label},
      {"position", {point.position.x(), point.position.y(), point.position.z()}},
      {"positionStatus", "defined"}});
  }
  return list;
}

Json markup(const char* type, const std::string& name, Json points)
{
  return {{"type", type}, {"name", name}, {"coordinateSystem", "LPS"},
    {"controlPoints", std::move(points)}};
}

std::string formatMarkups(const MeshLandmarks& landmarks, const std::string& fileName)
{
  std::vector<int> curveOf(landmarks.points.size(), -1);
  Json markups = Json::array();
  for (std::size_t c = 0; c < landmarks.closedCurves.size(); ++c)
  {
    const MeshLandmarks::ClosedCurve& curve = landmarks.closedCurves[c];
    for (const int point : curve.points)
    {
      if (curveOf[point] >= 0)
      {
        fail(fileName, curve.where,
          "passes through " + inQuotes(landmarks.points[point].label) +
            ", as another closed path does: 3D Slicer's markups cannot hold a point on two "
            "closed curves (write a densecorr landmark file)");
      }
      curveOf[point] = static_cast<int>(c);
    }
    markups.push_back(markup(
      "ClosedCurve", "closed path " + std::to_string(c), controlPoints(landmarks, curve.points)));
  }
  // Each open curve's first point is a point of a closed curve or of an
  // earlier open curve (checkMeshLandmarks): written again, with its label,
  // which is how the reader knows where the curve starts.
  for (std::size_t c = 0; c < landmarks.openCurves.size(); ++c)
  {
    const MeshLandmarks::OpenCurve& curve = landmarks.openCurves[c];
    for (const int point : curve.points)
    {
      curveOf[point] = static_cast<int>(c);
    }
    markups.push_back(
      markup("Curve", "open path " + std::to_string(c), controlPoints(landmarks, curve.points)));
  }
  std::vector<int> alone;
  for (std::size_t i = 0; i < curveOf.size(); ++i)
  {
    if (curveOf[i] < 0)
    {
      alone.push_back(static_cast<int>(i));
    }
  }
  if (!alone.empty())
  {
    markups.insert(
      markups.begin(), markup("Fiducial", "landmarks", controlPoints(landmarks, alone)));
  }
  const Json document = {{"@schema",
                           "https://raw.githubusercontent.com/slicer/slicer/master/Modules/"
                           "Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#"},
    {"markups", markups}};
  return document.dump(2) + "\n";
}

std::string formatCsv(const MeshLandmarks& landmarks, const std::string& fileName)
{
  // Open curves need closed ones (checkMeshLandmarks): refused with them.
  if (!landmarks.closedCurves.empty())
  {
    fail(fileName, "",
      "a CSV file has no closed paths: write a .mrk.json or a densecorr landmark "
      "file to keep them");
  }
  std::ostringstream text;
  text << std::setprecision(17) << "name,x,y,z\n";
  for (const MeshLandmarks::Point& point : landmarks.points)
  {
    std::string label = point.label;
    if (label.find_first_of("\r\n") != std::string::npos)
    {
      fail(fileName, point.where,
        "the label " + inQuotes(label) +
          " holds a line break, which "
          "a CSV row cannot: write a .mrk.json");
    }
    const bool quoted = label.find_first_of(",\"") != std::string::npos ||
      std::isspace(static_cast<unsigned char>(label.front())) ||
      std::isspace(static_cast<unsigned char>(label.back()));
    for (std::size_t at = label.find('"'); at != std::string::npos; at = label.find('"', at + 2))
    {
      label.insert(at, 1, '"');
    }
    text << (quoted ? "\"" + label + "\"" : label) << "," << point.position.x() << ","
         << point.position.y() << "," << point.position.z() << "\n";
  }
  return text.str();
}
} // namespace

std::string formatMeshLandmarks(
  const MeshLandmarks& landmarks, MeshLandmarkFormat format, const std::string& fileName)
{
  checkMeshLandmarks(landmarks);
  switch (format)
  {
    case MeshLandmarkFormat::SlicerMarkups:
      return formatMarkups(landmarks, fileName);
    case MeshLandmarkFormat::Csv:
      return formatCsv(landmarks, fileName);
    case MeshLandmarkFormat::SlicerFcsv:
      break;
  }
  fail(fileName, "",
    "densecorr writes 3D Slicer's markups as .mrk.json, which 3D Slicer reads, "
    "not .fcsv");
}

void checkMeshLandmarks(const MeshLandmarks& landmarks)
{
  // The collector checks the labels as a file's reader does.
  PointCollector points(landmarks.fileName);
  for (const MeshLandmarks::Point& point : landmarks.points)
  {
    if (!point.position.allFinite())
    {
      fail(landmarks.fileName, point.where + " (" + inQuotes(point.label) + ")",
        "has a coordinate that is not a finite number");
    }
    points.add(point.label, point.position, point.where);
  }
  points.take();
  for (const MeshLandmarks::ClosedCurve& curve : landmarks.closedCurves)
  {
    std::vector<int> sorted = curve.points;
    std::sort(sorted.begin(), sorted.end());
    if (sorted.size() < 3)
    {
      fail(landmarks.fileName, curve.where,
        "is a closed curve of " + std::to_string(sorted.size()) +
          " points, a closed path needs at least 3");
    }
    if (sorted.front() < 0 || sorted.back() >= static_cast<int>(landmarks.points.size()))
    {
      fail(landmarks.fileName, curve.where,
        "names a point outside 0.." + std::to_string(landmarks.points.size() - 1));
    }
    const auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
    if (repeated != sorted.end())
    {
      fail(landmarks.fileName, curve.where,
        "passes through " + inQuotes(landmarks.points[*repeated].label) +
          " twice: a closed path names each landmark once");
    }
  }
  checkOpenCurves(landmarks);
}

MeshLandmarks readMeshLandmarks(const std::string& fileName)
{
  const auto format = meshLandmarkFormatOf(fileName);
  if (!format)
  {
    throw Error(fileName + ": not a landmark file densecorr reads: its name must end in " +
      meshLandmarkEndings);
  }
  return parseMeshLandmarks(detail::readLandmarkText(fileName), *format, fileName);
}

} // namespace densecorr
