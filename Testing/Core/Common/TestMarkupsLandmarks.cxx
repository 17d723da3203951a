// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/MarkupsLandmarks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using densecorr::LandmarkFile;
using densecorr::LandmarkLocation;
using densecorr::MeshLandmarkFormat;
using densecorr::MeshLandmarks;

namespace
{
constexpr MeshLandmarkFormat markups = MeshLandmarkFormat::SlicerMarkups;
constexpr MeshLandmarkFormat fcsv = MeshLandmarkFormat::SlicerFcsv;
constexpr MeshLandmarkFormat csv = MeshLandmarkFormat::Csv;

/// A markups file holding the given markups.
std::string markupsFile(const std::string& markupList)
{
  return R"({"@schema": "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#",
  "markups": [)" +
    markupList + "]}";
}

/// A point list in `system` ("" for none) with the given control points.
std::string fiducials(const std::string& system, const std::string& points)
{
  return R"({"type": "Fiducial", "name": "F", )" +
    (system.empty() ? std::string() : R"("coordinateSystem": ")" + system + R"(", )") +
    R"("controlPoints": [)" + points + "]}";
}

std::string controlPoint(const std::string& label, const std::string& position)
{
  return R"({"id": "1", "label": ")" + label + R"(", "position": )" + position +
    R"(, "positionStatus": "defined"})";
}

const std::string threePoints = controlPoint("a", "[1.5, -2, 3]") + ", " +
  controlPoint("b", "[4, 5, 6]") + ", " + controlPoint("c", "[-7, 8, 9.25]");

std::string closedCurve(const std::string& name, const std::vector<std::string>& labels)
{
  std::string points;
  for (std::size_t k = 0; k < labels.size(); ++k)
  {
    points += (k ? ", " : "") + controlPoint(labels[k], "[" + std::to_string(k) + ", 0, 1]");
  }
  return R"({"type": "ClosedCurve", "name": ")" + name +
    R"(", "coordinateSystem": "LPS", "controlPoints": [)" + points + "]}";
}

/// An open curve ("Curve") through points labelled `labels`, at (k, 1, 1).
std::string openCurve(const std::string& name, const std::vector<std::string>& labels)
{
  std::string points;
  for (std::size_t k = 0; k < labels.size(); ++k)
  {
    points += (k ? ", " : "") + controlPoint(labels[k], "[" + std::to_string(k) + ", 1, 1]");
  }
  return R"({"type": "Curve", "name": ")" + name +
    R"(", "coordinateSystem": "LPS", "controlPoints": [)" + points + "]}";
}

const std::string fcsvHeader = "# Markups fiducial file version = 4.11\n";
const std::string fcsvColumns =
  "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\n";

std::string fcsvFile(const std::string& system, const std::string& rows)
{
  return fcsvHeader + "# CoordinateSystem = " + system + "\n" + fcsvColumns + rows;
}

const std::string fcsvRows =
  "vtkMRMLMarkupsFiducialNode_0,1.5,-2,3,0,0,0,1,1,1,0,a,,vtkMRMLModelNode4\n"
  "vtkMRMLMarkupsFiducialNode_1,4,5,6,0,0,0,1,1,1,0,b,,\n"
  "vtkMRMLMarkupsFiducialNode_2,-7,8,9.25,0,0,0,1,1,1,0,c,,\n";

std::string errorOf(const std::string& text, MeshLandmarkFormat format,
  const std::string& fileName = "mesh_landmarks")
{
  try
  {
    densecorr::parseMeshLandmarks(text, format, fileName);
  }
  catch (const densecorr::Error& error)
  {
    return error.what();
  }
  return "(no error)";
}

std::string pairingErrorOf(const MeshLandmarks& source, const MeshLandmarks& target)
{
  try
  {
    densecorr::pairMeshLandmarks(source, target);
  }
  catch (const densecorr::Error& error)
  {
    return error.what();
  }
  return "(no error)";
}

void expectPoints(const MeshLandmarks& landmarks, const std::vector<std::string>& labels,
  const std::vector<Eigen::Vector3d>& positions)
{
  ASSERT_EQ(landmarks.points.size(), labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    EXPECT_EQ(landmarks.points[i].label, labels[i]);
    EXPECT_EQ(landmarks.points[i].position, positions[i]) << labels[i];
  }
}

const std::vector<std::string> abc = {"a", "b", "c"};
// The three points of threePoints and fcsvRows as given, and as a RAS file
// gives them in LPS (x and y negated).
const std::vector<Eigen::Vector3d> given = {{1.5, -2, 3}, {4, 5, 6}, {-7, 8, 9.25}};
const std::vector<Eigen::Vector3d> fromRas = {{-1.5, 2, 3}, {-4, -5, 6}, {7, -8, 9.25}};
} // namespace

TEST(MarkupsLandmarks, MarkupsPointListsInLpsAreTakenAsTheyAre)
{
  const auto landmarks = densecorr::parseMeshLandmarks(
    markupsFile(fiducials("LPS", threePoints)), markups, "s.mrk.json");
  EXPECT_EQ(landmarks.fileName, "s.mrk.json");
  expectPoints(landmarks, abc, given);
  EXPECT_TRUE(landmarks.closedCurves.empty());
  EXPECT_EQ(landmarks.points[1].where, "markup \"F\", control point 1");
}

TEST(MarkupsLandmarks, MarkupsInRasAreConvertedToLps)
{
  expectPoints(
    densecorr::parseMeshLandmarks(markupsFile(fiducials("RAS", threePoints)), markups, "f"), abc,
    fromRas);
}

TEST(MarkupsLandmarks, AMarkupWithoutACoordinateSystemIsLpsAs3DSlicerReadsIt)
{
  expectPoints(densecorr::parseMeshLandmarks(markupsFile(fiducials("", threePoints)), markups, "f"),
    abc, given);
}

TEST(MarkupsLandmarks, EachMarkupHasItsOwnCoordinateSystem)
{
  const std::string text = markupsFile(fiducials("RAS", controlPoint("a", "[1, 2, 3]")) + ", " +
    fiducials("LPS", controlPoint("b", "[1, 2, 3]")));
  expectPoints(
    densecorr::parseMeshLandmarks(text, markups, "f"), {"a", "b"}, {{-1, -2, 3}, {1, 2, 3}});
}

TEST(MarkupsLandmarks, AClosedCurveIsAClosedPathThroughItsControlPoints)
{
  const std::string text = markupsFile(closedCurve("rim", {"r0", "r1", "r2", "r3"}) + ", " +
    fiducials("LPS", controlPoint("nose", "[0, 0, 5]")));
  const auto landmarks = densecorr::parseMeshLandmarks(text, markups, "f");
  ASSERT_EQ(landmarks.points.size(), 5u);
  ASSERT_EQ(landmarks.closedCurves.size(), 1u);
  EXPECT_EQ(landmarks.closedCurves[0].points, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(landmarks.closedCurves[0].where, "markup \"rim\"");
  EXPECT_EQ(landmarks.points[4].label, "nose");
}

TEST(MarkupsLandmarks, AnOpenCurveIsAnOpenPathFromThePointItsFirstLabelNames)
{
  // The open curves come before the closed curve they start on: a start is
  // found by its label wherever it is. The first control point of each is at
  // a position of its own, which is not read.
  const std::string text = markupsFile(openCurve("slit", {"r1", "s1", "s2"}) + ", " +
    openCurve("branch", {"s1", "t1"}) + ", " + closedCurve("rim", {"r0", "r1", "r2"}) + ", " +
    fiducials("LPS", controlPoint("nose", "[0, 0, 5]")));
  const auto landmarks = densecorr::parseMeshLandmarks(text, markups, "f");
  std::vector<std::string> labels;
  for (const auto& point : landmarks.points)
  {
    labels.push_back(point.label);
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"s1", "s2", "t1", "r0", "r1", "r2", "nose"}));
  ASSERT_EQ(landmarks.openCurves.size(), 2u);
  EXPECT_EQ(landmarks.openCurves[0].points, (std::vector<int>{4, 0, 1}));
  EXPECT_EQ(landmarks.openCurves[0].where, "markup \"slit\"");
  EXPECT_EQ(landmarks.openCurves[1].points, (std::vector<int>{0, 2}));
  EXPECT_EQ(landmarks.closedCurves[0].points, (std::vector<int>{3, 4, 5}));
  // r1 is where the closed curve has it, (1, 0, 1), not the slit's (0, 1, 1).
  EXPECT_EQ(landmarks.points[4].position, Eigen::Vector3d(1, 0, 1));
  EXPECT_EQ(landmarks.points[0].position, Eigen::Vector3d(1, 1, 1));
  // As a landmark file: the open paths, and their landmarks on the boundary.
  const LandmarkFile file = densecorr::landmarkFileOf(landmarks);
  EXPECT_EQ(file.openPaths, (std::vector<std::vector<int>>{{4, 0, 1}, {0, 2}}));
  EXPECT_EQ(
    file.boundaryLandmarks(), (std::vector<bool>{true, true, true, true, true, true, false}));
}

TEST(MarkupsLandmarks, FcsvInLpsOrRasByNameOrByOldNumber)
{
  expectPoints(densecorr::parseMeshLandmarks(fcsvFile("LPS", fcsvRows), fcsv, "f"), abc, given);
  expectPoints(densecorr::parseMeshLandmarks(fcsvFile("1", fcsvRows), fcsv, "f"), abc, given);
  expectPoints(densecorr::parseMeshLandmarks(fcsvFile("RAS", fcsvRows), fcsv, "f"), abc, fromRas);
  expectPoints(densecorr::parseMeshLandmarks(fcsvFile("0", fcsvRows), fcsv, "f"), abc, fromRas);
}

TEST(MarkupsLandmarks, FcsvQuotedLabelsCrLfAndSlicer5sExtraColumns)
{
  const std::string text = "\xEF\xBB\xBF" + fcsvHeader + "# CoordinateSystem = LPS\r\n" +
    fcsvColumns + "0,1,2,3,0,0,0,1,1,1,0,\"tip, left\",a \"\"quoted\"\" note,,2,0\r\n\r\n";
  const auto landmarks = densecorr::parseMeshLandmarks(text, fcsv, "f");
  expectPoints(landmarks, {"tip, left"}, {{1, 2, 3}});
  EXPECT_EQ(landmarks.points[0].where, "line 4");
}

TEST(MarkupsLandmarks, CsvByNameOrLabelTakenAsGiven)
{
  const std::string rows = "a,1.5,-2,3\nb, 4 , 5, 6\nc,-7,8,+9.25\n";
  expectPoints(densecorr::parseMeshLandmarks("name,x,y,z\n" + rows, csv, "f"), abc, given);
  expectPoints(densecorr::parseMeshLandmarks("Label,X,Y,Z\r\n" + rows, csv, "f"), abc, given);
}

TEST(MarkupsLandmarks, CsvColumnsMayComeInAnyOrderAmongOthers)
{
  const std::string text = "z,note,name,y,x\n3,first,a,-2,1.5\n6,\"b, c\",b,5,4\n9.25,,c,8,-7\n";
  expectPoints(densecorr::parseMeshLandmarks(text, csv, "f"), abc, given);
}

TEST(MarkupsLandmarks, CsvOf3DSlicersExportInLpsOrRas)
{
  const std::string rows = "a,1.5,-2,3,1,1,1,0,\nb,4,5,6,1,1,1,0,\nc,-7,8,9.25,1,1,1,0,last\n";
  const std::string columns = ",defined,selected,visible,locked,description\n";
  expectPoints(densecorr::parseMeshLandmarks("label,l,p,s" + columns + rows, csv, "f"), abc, given);
  expectPoints(
    densecorr::parseMeshLandmarks("label,r,a,s" + columns + rows, csv, "f"), abc, fromRas);
  EXPECT_NE(errorOf("label,r,a,s" + columns + "a,1,2,3,0,1,1,0,\n", csv, "f.csv")
              .find("f.csv: line 2 (\"a\"): is not placed (defined is 0)"),
    std::string::npos);
}

namespace
{
struct BadCase
{
  const char* what;
  MeshLandmarkFormat format;
  std::string text;
  std::string expected;
};

std::vector<BadCase> badMarkups()
{
  return {
    {"not JSON", markups, "{\"markups\": [\n  {\"type\": \"Fiducial\",,}]}",
      "m: not valid JSON: parse error at line 2, column 23: syntax error while parsing object "
      "key"},
    {"not markups", markups, R"({"format": "densecorr-landmarks"})",
      "m: not a 3D Slicer markups file: expected a JSON object with a \"markups\" array"},
    {"duplicate key", markups, markupsFile(R"({"type": "Fiducial", "type": "Fiducial"})"),
      "m: at /markups/0: duplicate key \"type\""},
    {"unknown coordinate system", markups, markupsFile(fiducials("IJK", threePoints)),
      "m: markup \"F\": \"coordinateSystem\" is \"IJK\", expected \"LPS\" or \"RAS\""},
    {"a line", markups, markupsFile(R"({"type": "Line", "controlPoints": []})"),
      "m: markup 0: \"type\" is \"Line\": densecorr reads point lists (\"Fiducial\"), closed "
      "curves (\"ClosedCurve\") and open curves (\"Curve\")"},
    {"open curve from no closed curve", markups,
      markupsFile(closedCurve("rim", abc) + ", " + openCurve("slit", {"x", "y"})),
      "m: markup \"slit\": starts at \"x\", which is on no closed path and no earlier open path"},
    {"open curve from a later open curve", markups,
      markupsFile(closedCurve("rim", abc) + ", " + openCurve("twig", {"x", "y"}) + ", " +
        openCurve("slit", {"a", "x"})),
      "m: markup \"twig\": starts at \"x\", which is on no closed path and no earlier open path"},
    {"open curve of 1", markups,
      markupsFile(closedCurve("rim", abc) + ", " + openCurve("slit", {"a"})),
      "m: markup \"slit\": has 1 landmarks, an open path needs at least 2"},
    {"open curve without a closed curve", markups,
      markupsFile(fiducials("LPS", threePoints) + ", " + openCurve("slit", {"a", "x"})),
      "m: markup \"slit\": there is no closed path"},
    {"open curve back onto the closed curve", markups,
      markupsFile(closedCurve("rim", abc) + ", " + openCurve("slit", {"a", "x", "b"})),
      "m: markup \"slit\", control point 2 (\"b\"): the label \"b\" is repeated"},
    {"open curves sharing a later point", markups,
      markupsFile(closedCurve("rim", abc) + ", " + openCurve("one", {"a", "x"}) + ", " +
        openCurve("two", {"b", "y"}) + ", " + openCurve("three", {"x", "z"}) + ", " +
        openCurve("four", {"y", "z"})),
      "m: markup \"four\", control point 1 (\"z\"): the label \"z\" is repeated"},
    {"no type", markups, markupsFile(R"({"name": "G", "controlPoints": []})"),
      "m: markup \"G\": has no \"type\""},
    {"missing label", markups, markupsFile(fiducials("LPS", R"({"position": [1, 2, 3]})")),
      "m: markup \"F\", control point 0: has no \"label\": the two meshes' landmarks are matched "
      "by label"},
    {"empty label", markups, markupsFile(fiducials("LPS", controlPoint("", "[1, 2, 3]"))),
      "m: markup \"F\", control point 0: has no label"},
    {"repeated label", markups,
      markupsFile(
        fiducials("LPS", threePoints) + ", " + fiducials("RAS", controlPoint("b", "[1, 2, 3]"))),
      "m: markup \"F\", control point 0 (\"b\"): the label \"b\" is repeated (markup \"F\", "
      "control point 1 has it too): labels must be unique within a file"},
    {"position of 2", markups, markupsFile(fiducials("LPS", controlPoint("a", "[1, 2]"))),
      "m: markup \"F\", control point 0 (\"a\"): \"position\" must be an array of 3 numbers, got "
      "[1,2]"},
    {"NaN position", markups, markupsFile(fiducials("LPS", controlPoint("a", "[NaN, 2, 3]"))),
      "syntax error while parsing value - invalid literal; last read: '\"position\": [N'"},
    {"not placed", markups,
      markupsFile(fiducials(
        "LPS", R"({"label": "a", "position": [0, 0, 0], "positionStatus": "undefined"})")),
      "m: markup \"F\", control point 0 (\"a\"): \"positionStatus\" is \"undefined\": only a "
      "placed point (\"defined\") can be a landmark"},
    {"closed curve of 2", markups, markupsFile(closedCurve("rim", {"a", "b"})),
      "m: markup \"rim\": is a closed curve of 2 control points, a closed path needs at least 3"},
    {"no landmark", markups, markupsFile(fiducials("LPS", "")), "m: holds no landmark"},
  };
}

std::vector<BadCase> badTables()
{
  return {
    {"no coordinate system", fcsv, fcsvHeader + fcsvColumns + fcsvRows,
      "m: has no \"# CoordinateSystem = LPS\" (or RAS) line: without it, LPS positions cannot be "
      "told from RAS ones"},
    {"unknown coordinate system", fcsv, fcsvFile("2", fcsvRows),
      "m: line 2: the coordinate system is \"2\", expected LPS or RAS (or, in older files, 1 for "
      "LPS and 0 for RAS)"},
    {"two coordinate systems", fcsv, fcsvFile("LPS", "# CoordinateSystem = RAS\n" + fcsvRows),
      "m: line 4: a second coordinate system, other than the first"},
    {"short fcsv row", fcsv, fcsvFile("LPS", "0,1,2,3,0,0,0,1\n"),
      "m: line 4: has 8 columns, expected at least 12"},
    {"fcsv x not a number", fcsv, fcsvFile("LPS", "0,one,2,3,0,0,0,1,1,1,0,a,,\n"),
      "m: line 4 (\"a\"): x is \"one\", not a number"},
    {"fcsv NaN", fcsv, fcsvFile("LPS", "0,1,nan,3,0,0,0,1,1,1,0,a,,\n"),
      "m: line 4 (\"a\"): y is \"nan\": coordinates must be finite"},
    {"fcsv empty label", fcsv, fcsvFile("LPS", "0,1,2,3,0,0,0,1,1,1,0,,,\n"),
      "m: line 4: has no label"},
    {"fcsv repeated label", fcsv, fcsvFile("RAS", fcsvRows + "3,1,2,3,0,0,0,1,1,1,0,a,,\n"),
      "m: line 7 (\"a\"): the label \"a\" is repeated (line 4 has it too)"},
    {"unclosed quote", fcsv, fcsvFile("LPS", "0,1,2,3,0,0,0,1,1,1,0,\"a,,\n"),
      "m: line 4: field 12 opens a quote that is not closed"},
    {"text after a quote", fcsv, fcsvFile("LPS", "0,1,2,3,0,0,0,1,1,1,0,\"a\"b,,\n"),
      "m: line 4: field 12 has text after its closing quote"},
    {"empty csv", csv, "\n\n", "m: is empty: expected a header name,x,y,z and a row per landmark"},
    {"csv without a header", csv, "a,1,2,3\n",
      "m: line 1: expected a header naming the columns name (or label), x, y and z, got "
      "\"a,1,2,3\""},
    {"csv header without z", csv, "name,x,y\na,1,2\n", "m: line 1: expected a header naming"},
    {"csv row too short", csv, "name,x,y,z\na,1,2,3\n\nb,1,2\n",
      "m: line 4: has 3 columns, the header (line 1) has 4"},
    {"csv row too long", csv, "name,x,y,z\na,1,2,3,4\n",
      "m: line 2: has 5 columns, the header (line 1) has 4"},
    {"csv NaN", csv, "name,x,y,z\nnose,1,2,NaN\n",
      "m: line 2 (\"nose\"): z is \"NaN\": coordinates must be finite"},
    {"csv infinity", csv, "name,x,y,z\nnose,-inf,2,3\n",
      "m: line 2 (\"nose\"): x is \"-inf\": coordinates must be finite"},
    {"csv empty number", csv, "name,x,y,z\nnose,1,,3\n",
      "m: line 2 (\"nose\"): y is \"\", not a number"},
    {"csv overflow", csv, "name,x,y,z\nnose,1e400,2,3\n",
      "m: line 2 (\"nose\"): x is \"1e400\", out of the range of a double"},
    {"csv trailing text", csv, "name,x,y,z\nnose,1.5mm,2,3\n",
      "m: line 2 (\"nose\"): x is \"1.5mm\", not a number"},
    {"csv empty name", csv, "name,x,y,z\n,1,2,3\n", "m: line 2: has no label"},
    {"csv repeated name", csv, "name,x,y,z\nnose,1,2,3\nnose,4,5,6\n",
      "m: line 3 (\"nose\"): the label \"nose\" is repeated (line 2 has it too)"},
    {"csv header only", csv, "name,x,y,z\n", "m: holds no landmark"},
  };
}
} // namespace

TEST(MarkupsLandmarks, EveryBadFileNamesTheFileTheMarkupTheLineAndTheLabel)
{
  std::vector<BadCase> cases = badMarkups();
  for (BadCase& bad : badTables())
  {
    cases.push_back(std::move(bad));
  }
  for (const BadCase& bad : cases)
  {
    const std::string message = errorOf(bad.text, bad.format, "m");
    EXPECT_NE(message.find(bad.expected), std::string::npos)
      << bad.what << ": expected \"" << bad.expected << "\" in\n  " << message;
  }
}

TEST(MarkupsLandmarks, FormatsAreKnownByTheirEndingInAnyCase)
{
  EXPECT_EQ(densecorr::meshLandmarkFormatOf("dir.csv/head.mrk.json"), markups);
  EXPECT_EQ(densecorr::meshLandmarkFormatOf("HEAD.MRK.JSON"), markups);
  EXPECT_EQ(densecorr::meshLandmarkFormatOf("head.fcsv"), fcsv);
  EXPECT_EQ(densecorr::meshLandmarkFormatOf("head.CSV"), csv);
  EXPECT_EQ(densecorr::meshLandmarkFormatOf("head.json"), std::nullopt);
  EXPECT_EQ(densecorr::meshLandmarkFormatOf("head.landmarks.json"), std::nullopt);
  EXPECT_EQ(densecorr::meshLandmarkFormatOf("fcsv"), std::nullopt);
}

TEST(MarkupsLandmarks, ReadingNamesTheFileOfAnUnknownKindOrAMissingOne)
{
  try
  {
    densecorr::readMeshLandmarks("head.txt");
    ADD_FAILURE() << "no error";
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_STREQ(error.what(),
      "head.txt: not a landmark file densecorr reads: its name must end in .mrk.json (3D Slicer "
      "markups), .fcsv (3D Slicer's older point lists) or .csv");
  }
  try
  {
    densecorr::readLandmarkPair("no/such/a.csv", "no/such/b.csv");
    ADD_FAILURE() << "no error";
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_STREQ(error.what(), "no/such/a.csv: cannot open file");
  }
}

namespace
{
MeshLandmarks parsed(const std::string& text, MeshLandmarkFormat format, const std::string& name)
{
  return densecorr::parseMeshLandmarks(text, format, name);
}

std::string curvesFile(const std::vector<std::vector<std::string>>& curves)
{
  std::string list;
  for (std::size_t c = 0; c < curves.size(); ++c)
  {
    list += (c ? ", " : "") + closedCurve("curve" + std::to_string(c), curves[c]);
  }
  return markupsFile(list);
}
} // namespace

TEST(MarkupsLandmarks, PairingMatchesLabelsInTheSourcesOrderAsPoints)
{
  const auto source = parsed(markupsFile(fiducials("RAS", threePoints)), markups, "s.mrk.json");
  const auto target = parsed("name,x,y,z\nc,7,8,9\na,1,2,3\nb,4,5,6\n", csv, "t.csv");
  const LandmarkFile file = densecorr::pairMeshLandmarks(source, target);
  EXPECT_EQ(file.fileName, "s.mrk.json and t.csv");
  ASSERT_EQ(file.landmarks.size(), 3u);
  EXPECT_TRUE(file.closedPaths.empty());
  const std::vector<Eigen::Vector3d> targetPoints = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  for (std::size_t i = 0; i < 3; ++i)
  {
    EXPECT_EQ(file.landmarks[i].name, abc[i]);
    EXPECT_EQ(file.landmarks[i].source.kind, LandmarkLocation::Kind::Point);
    EXPECT_EQ(file.landmarks[i].target.kind, LandmarkLocation::Kind::Point);
    EXPECT_EQ(file.landmarks[i].source.point, fromRas[i]);
    EXPECT_EQ(file.landmarks[i].target.point, targetPoints[i]);
  }
}

TEST(MarkupsLandmarks, ClosedCurvesPairIntoClosedPathsFromAnyStart)
{
  const auto source = parsed(curvesFile({{"p", "q", "r", "s"}, {"u", "v", "w"}}), markups, "s");
  const auto target = parsed(curvesFile({{"w", "u", "v"}, {"r", "s", "p", "q"}}), markups, "t");
  const LandmarkFile file = densecorr::pairMeshLandmarks(source, target);
  ASSERT_EQ(file.closedPaths.size(), 2u);
  EXPECT_EQ(file.closedPaths[0], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(file.closedPaths[1], (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(file.landmarks[6].name, "w");
  // Written and read back as densecorr's own file: the same paths and
  // positions, to the last bit.
  const LandmarkFile back =
    densecorr::parseLandmarks(densecorr::formatLandmarks(file, "l.json"), "l.json");
  EXPECT_EQ(back.closedPaths, file.closedPaths);
  for (std::size_t i = 0; i < file.landmarks.size(); ++i)
  {
    EXPECT_EQ(back.landmarks[i].source.point, file.landmarks[i].source.point);
    EXPECT_EQ(back.landmarks[i].target.point, file.landmarks[i].target.point);
  }
}

TEST(MarkupsLandmarks, PairingErrorsSayWhichMeshLacksWhat)
{
  const auto abcSource = parsed("name,x,y,z\na,1,2,3\nb,4,5,6\nc,7,8,9\n", csv, "s.csv");
  const auto abTarget = parsed("name,x,y,z\na,1,2,3\nb,4,5,6\n", csv, "t.csv");
  EXPECT_EQ(pairingErrorOf(abcSource, abTarget),
    "t.csv (target): has no landmark \"c\" of s.csv (source): the two meshes' landmarks are "
    "matched by label, so both files must give the same labels");
  const auto abdeTarget = parsed("name,x,y,z\na,1,2,3\nb,4,5,6\nd,0,0,0\ne,1,1,1\n", csv, "t.csv");
  EXPECT_NE(pairingErrorOf(abcSource, abdeTarget)
              .find("t.csv (target): has no landmark \"c\" of s.csv (source)"),
    std::string::npos);
  const auto abcdeSource =
    parsed("name,x,y,z\na,1,2,3\nb,4,5,6\nc,7,8,9\nd,0,0,0\ne,1,1,1\n", csv, "s.csv");
  // Here the source lacks what the target has.
  EXPECT_NE(pairingErrorOf(abTarget, abcdeSource)
              .find("t.csv (source): has no landmarks \"c\", \"d\", \"e\" of s.csv (target)"),
    std::string::npos);
}

TEST(MarkupsLandmarks, ClosedCurvesMustMatchInLabelsAndCyclicOrder)
{
  const auto source = parsed(curvesFile({{"p", "q", "r", "s"}}), markups, "s");
  const auto reordered = parsed(curvesFile({{"p", "r", "q", "s"}}), markups, "t");
  EXPECT_EQ(pairingErrorOf(source, reordered),
    "s (source): markup \"curve0\": the closed curve (p, q, r, s) is (p, r, q, s) in t (target, "
    "markup \"curve0\"): a closed curve must name the same labels in the same cyclic order on "
    "both meshes");
  const auto reversed = parsed(curvesFile({{"r", "q", "p", "s"}}), markups, "t");
  EXPECT_NE(pairingErrorOf(source, reversed)
              .find("is (r, q, p, s) in t (target, markup \"curve0\"), which runs the other way "
                    "round: a closed curve must"),
    std::string::npos);
  // The same labels, but on no curve of a target that draws another curve.
  std::string points;
  for (const char* label : {"p", "q", "r", "s"})
  {
    points += (points.empty() ? "" : ", ") + controlPoint(label, "[0, 0, 0]");
  }
  const auto twoCurves = parsed(curvesFile({{"p", "q", "r"}, {"s", "t", "u"}}), markups, "s");
  const auto otherCurve =
    parsed(markupsFile(closedCurve("curve0", {"s", "t", "u"}) + ", " +
             fiducials("LPS",
               controlPoint("p", "[0, 0, 0]") + ", " + controlPoint("q", "[0, 1, 0]") + ", " +
                 controlPoint("r", "[1, 0, 0]"))),
      markups, "t");
  EXPECT_EQ(pairingErrorOf(twoCurves, otherCurve),
    "s (source): markup \"curve0\": the closed curve (p, q, r) has no counterpart in t "
    "(target): no closed curve there passes through \"p\"");
  EXPECT_EQ(pairingErrorOf(otherCurve, twoCurves),
    "s (target): markup \"curve0\": the closed curve (p, q, r) has no counterpart in t "
    "(source)");
}

TEST(MarkupsLandmarks, AMeshThatDrawsNoCurveTakesTheOthers)
{
  const auto curves = parsed(curvesFile({{"p", "q", "r"}, {"s", "t", "u"}}), markups, "s");
  std::string points;
  for (const char* label : {"u", "t", "s", "r", "q", "p"})
  {
    points += (points.empty() ? "" : ", ") + controlPoint(label, "[0, 0, 0]");
  }
  const auto noCurve = parsed(markupsFile(fiducials("LPS", points)), markups, "t");
  // Either way round, the paths are the curves', in the source's landmark order.
  const LandmarkFile forwards = densecorr::pairMeshLandmarks(curves, noCurve);
  ASSERT_EQ(forwards.closedPaths.size(), 2u);
  EXPECT_EQ(forwards.closedPaths[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(forwards.closedPaths[1], (std::vector<int>{3, 4, 5}));
  const LandmarkFile backwards = densecorr::pairMeshLandmarks(noCurve, curves);
  ASSERT_EQ(backwards.closedPaths.size(), 2u);
  EXPECT_EQ(backwards.closedPaths[0], (std::vector<int>{5, 4, 3}));
  EXPECT_EQ(backwards.closedPaths[1], (std::vector<int>{2, 1, 0}));
}

TEST(MarkupsLandmarks, OpenCurvesPairInOrderOrComeFromTheMeshThatDrawsThem)
{
  const std::string rim = closedCurve("rim", {"a", "b", "c"});
  const auto slits = parsed(markupsFile(rim + ", " + openCurve("slit", {"a", "d", "e"}) + ", " +
                              openCurve("twig", {"d", "f"})),
    markups, "s");
  // The same curves in another order of markups, the closed one from
  // another start.
  const auto same =
    parsed(markupsFile(openCurve("slit", {"a", "d", "e"}) + ", " + openCurve("twig", {"d", "f"}) +
             ", " + closedCurve("rim", {"c", "a", "b"})),
      markups, "t");
  const LandmarkFile paired = densecorr::pairMeshLandmarks(slits, same);
  EXPECT_EQ(paired.openPaths, (std::vector<std::vector<int>>{{0, 3, 4}, {3, 5}}));
  EXPECT_EQ(paired.closedPaths, (std::vector<std::vector<int>>{{0, 1, 2}}));
  // A mesh that draws no open curve (here: no curve at all, or the closed
  // one only) takes the other's, in the source's landmark order.
  std::string points;
  for (const char* label : {"f", "e", "d", "c", "b", "a"})
  {
    points += (points.empty() ? "" : ", ") + controlPoint(label, "[0, 0, 0]");
  }
  const auto noCurve = parsed(markupsFile(fiducials("LPS", points)), markups, "t");
  const auto closedOnly =
    parsed(markupsFile(fiducials("LPS",
                         controlPoint("d", "[0, 0, 0]") + ", " + controlPoint("e", "[0, 0, 1]") +
                           ", " + controlPoint("f", "[0, 1, 0]")) +
             ", " + rim),
      markups, "t");
  EXPECT_EQ(densecorr::pairMeshLandmarks(slits, noCurve).openPaths, paired.openPaths);
  EXPECT_EQ(densecorr::pairMeshLandmarks(slits, closedOnly).openPaths, paired.openPaths);
  const LandmarkFile backwards = densecorr::pairMeshLandmarks(noCurve, slits);
  EXPECT_EQ(backwards.openPaths, (std::vector<std::vector<int>>{{5, 2, 1}, {2, 0}}));
  EXPECT_EQ(backwards.closedPaths, (std::vector<std::vector<int>>{{5, 4, 3}}));
  // Another order of the labels, or a curve on one mesh only, is an error.
  const auto other = parsed(markupsFile(rim + ", " + openCurve("slit", {"a", "e", "d"}) + ", " +
                              openCurve("twig", {"e", "f"})),
    markups, "t");
  EXPECT_EQ(pairingErrorOf(slits, other),
    "s (source): markup \"slit\": the open curve (a, d, e) has no counterpart in t (target): an "
    "open curve must name the same labels in the same order on both meshes");
  const auto fewer = parsed(markupsFile(rim + ", " + openCurve("slit", {"a", "d", "e"}) + ", " +
                              fiducials("LPS", controlPoint("f", "[0, 0, 0]"))),
    markups, "t");
  EXPECT_EQ(pairingErrorOf(fewer, slits),
    "s (target): markup \"twig\": the open curve (d, f) has no counterpart in t (source)");
  // Data may draw the reverse of a curve (the file's labels cannot).
  MeshLandmarks reversed = slits;
  reversed.fileName = "r";
  reversed.openCurves = {slits.openCurves[1], {{4, 3, 0}, "backwards"}};
  EXPECT_EQ(pairingErrorOf(slits, reversed),
    "s (source): markup \"slit\": the open curve (a, d, e) has no counterpart in r (target): "
    "backwards there runs the other way round: an open curve must name the same labels in the "
    "same order on both meshes");
}

TEST(MarkupsLandmarks, ATemplatesOpenPathsAreTheOnesATargetMayGive)
{
  const auto slits =
    parsed(markupsFile(closedCurve("rim", abc) + ", " + openCurve("slit", {"a", "d", "e"}) + ", " +
             openCurve("twig", {"d", "f"})),
      markups, "template.mrk.json");
  const LandmarkFile templateFile = densecorr::landmarkFileOf(slits);
  const LandmarkFile pair = densecorr::pairWithTemplate(templateFile, slits);
  EXPECT_EQ(pair.openPaths, templateFile.openPaths);
  MeshLandmarks noOpen = slits;
  noOpen.openCurves.clear();
  EXPECT_EQ(densecorr::pairWithTemplate(templateFile, noOpen).openPaths, templateFile.openPaths);
  const auto errorWith = [&](const MeshLandmarks& target)
  {
    try
    {
      densecorr::pairWithTemplate(templateFile, target);
    }
    catch (const densecorr::Error& error)
    {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  MeshLandmarks one = slits;
  one.fileName = "t.mrk.json";
  one.openCurves.pop_back();
  EXPECT_EQ(errorWith(one), "t.mrk.json: gives 1 open paths, the template template.mrk.json 2");
  MeshLandmarks other = one;
  other.openCurves = {{{0, 4}, "markup \"x\""}};
  EXPECT_EQ(errorWith(other),
    "t.mrk.json: the open path (\"a\", \"e\") is none of template.mrk.json's (the template's): a "
    "target's open paths, if it gives any, are the template's");
  // A target's densecorr file alike.
  LandmarkFile otherFile = templateFile;
  otherFile.fileName = "t.json";
  otherFile.openPaths = {{0, 4}};
  EXPECT_THROW(densecorr::pairWithTemplate(templateFile, otherFile), densecorr::Error);
  otherFile.openPaths = templateFile.openPaths;
  EXPECT_EQ(densecorr::pairWithTemplate(templateFile, otherFile).openPaths, templateFile.openPaths);
}

TEST(MarkupsLandmarks, CurvesThatShareAPointPairOneToOne)
{
  // Data from VTK may put one landmark on two paths (a file's labels cannot).
  densecorr::MeshLandmarks source;
  source.fileName = "s";
  for (const char* label : {"a", "b", "c", "d", "e"})
  {
    source.points.push_back({label, Eigen::Vector3d::Zero(), label});
  }
  source.closedCurves = {{{0, 1, 2}, "one"}, {{0, 3, 4}, "two"}};
  densecorr::MeshLandmarks target = source;
  target.fileName = "t";
  target.closedCurves = {{{4, 0, 3}, "two"}, {{1, 2, 0}, "one"}};
  densecorr::checkMeshLandmarks(source);
  const LandmarkFile file = densecorr::pairMeshLandmarks(source, target);
  ASSERT_EQ(file.closedPaths.size(), 2u);
  EXPECT_EQ(file.closedPaths[1], (std::vector<int>{0, 3, 4}));
  target.closedCurves[0].points = {0, 4, 3};
  EXPECT_NE(pairingErrorOf(source, target).find("runs the other way round"), std::string::npos);
}

TEST(MarkupsLandmarks, LandmarksAsDataAreCheckedAsFilesAre)
{
  densecorr::MeshLandmarks landmarks;
  landmarks.fileName = "picked";
  landmarks.points = {
    {"a", {0, 0, 0}, "point 0"}, {"b", {1, 0, 0}, "point 1"}, {"c", {0, 1, 0}, "point 2"}};
  densecorr::checkMeshLandmarks(landmarks);
  const auto errorOf = [](const densecorr::MeshLandmarks& bad)
  {
    try
    {
      densecorr::checkMeshLandmarks(bad);
    }
    catch (const densecorr::Error& error)
    {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  auto bad = landmarks;
  bad.points[2].label = "a";
  EXPECT_NE(errorOf(bad).find("picked: point 2 (\"a\"): the label \"a\" is repeated (point 0"),
    std::string::npos)
    << errorOf(bad);
  bad = landmarks;
  bad.points[1].position.y() = std::nan("");
  EXPECT_EQ(errorOf(bad), "picked: point 1 (\"b\"): has a coordinate that is not a finite number");
  bad = landmarks;
  bad.closedCurves = {{{0, 1, 3}, "closed path 0"}};
  EXPECT_EQ(errorOf(bad), "picked: closed path 0: names a point outside 0..2");
  bad.closedCurves = {{{0, 1, 1}, "closed path 0"}};
  EXPECT_NE(errorOf(bad).find("passes through \"b\" twice"), std::string::npos);
  bad = landmarks;
  bad.points.push_back({"d", {1, 1, 0}, "point 3"});
  bad.openCurves = {{{0, 3}, "open path 0"}};
  EXPECT_EQ(errorOf(bad),
    "picked: open path 0: there is no closed path: an open path (a slit) starts at a landmark on "
    "a closed path, so open paths need at least one");
  bad.closedCurves = {{{0, 1, 2}, "closed path 0"}};
  densecorr::checkMeshLandmarks(bad);
  bad.openCurves = {{{0, 4}, "open path 0"}};
  EXPECT_EQ(
    errorOf(bad), "picked: open path 0: entry 1 is landmark index 4, but there are 4 landmarks");
  bad.openCurves = {{{3, 0}, "open path 0"}};
  EXPECT_NE(errorOf(bad).find("picked: open path 0: starts at \"d\", which is on no closed path"),
    std::string::npos);
  bad.openCurves = {{{0, 3}, "open path 0"}, {{1, 3}, "open path 1"}};
  EXPECT_NE(errorOf(bad).find("picked: open path 1: entry 1, \"d\", is on open path 0 too"),
    std::string::npos);
  bad = landmarks;
  bad.points.clear();
  EXPECT_EQ(errorOf(bad), "picked: holds no landmark");
}

TEST(MarkupsLandmarks, OneSideOfAFileAsTheLandmarksOfItsMesh)
{
  densecorr::TriangleMesh square;
  square.points.resize(4, 3);
  square.points << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  square.triangles.resize(2, 3);
  square.triangles << 0, 1, 2, 0, 2, 3;
  const LandmarkFile file = densecorr::parseLandmarks(R"({"format": "densecorr-landmarks",
    "version": 1, "landmarks": [
    {"name": "a", "source": {"vertex": 2}, "target": {"point": [0.5, 0.5, 3]}},
    {"name": "b", "source": {"face": 1, "barycentric": [0.5, 0.5, 0]}, "target": {"point": [1, 0, 0]}},
    {"name": "c", "source": {"vertex": 3}, "target": {"point": [0, 1, 0]}}],
    "closed_paths": [["a", "b", "c"]]})",
    "pair.json");
  const auto source = densecorr::meshLandmarksOf(file, densecorr::Side::Source, &square, "square");
  EXPECT_EQ(source.points[0].position, Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(source.points[1].position, Eigen::Vector3d(0.5, 0.5, 0));
  ASSERT_EQ(source.closedCurves.size(), 1u);
  EXPECT_EQ(source.closedCurves[0].points, (std::vector<int>{0, 1, 2}));
  // A point location is snapped onto the mesh when there is one, else kept.
  const auto onSquare = densecorr::meshLandmarksOf(file, densecorr::Side::Target, &square, "sq");
  EXPECT_EQ(onSquare.points[0].position, Eigen::Vector3d(0.5, 0.5, 0));
  const auto asWritten = densecorr::meshLandmarksOf(file, densecorr::Side::Target, nullptr, "");
  EXPECT_EQ(asWritten.points[0].position, Eigen::Vector3d(0.5, 0.5, 3));
  try
  {
    densecorr::meshLandmarksOf(file, densecorr::Side::Source, nullptr, "the source mesh");
    ADD_FAILURE() << "a vertex location was placed without its mesh";
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_NE(std::string(error.what())
                .find("pair.json (source): landmark \"a\": is given as a "
                      "vertex of the mesh, so it can only be placed with "
                      "the mesh: give the source mesh"),
      std::string::npos)
      << error.what();
  }
  const LandmarkFile same = densecorr::landmarkFileOf(source);
  ASSERT_EQ(same.landmarks.size(), 3u);
  EXPECT_EQ(same.landmarks[1].target.point, Eigen::Vector3d(0.5, 0.5, 0));
  EXPECT_EQ(same.closedPaths, file.closedPaths);
  EXPECT_TRUE(same.openPaths.empty());
  // Open paths become open curves and back.
  LandmarkFile slit = file;
  densecorr::Landmark d = slit.landmarks[2];
  d.name = "d";
  d.source.surface.vertex = 0;
  d.target.point = Eigen::Vector3d(0, 0, 0);
  slit.landmarks.push_back(d);
  slit.openPaths = {{1, 3}};
  const auto slitSide = densecorr::meshLandmarksOf(slit, densecorr::Side::Source, &square, "sq");
  ASSERT_EQ(slitSide.openCurves.size(), 1u);
  EXPECT_EQ(slitSide.openCurves[0].points, (std::vector<int>{1, 3}));
  EXPECT_EQ(slitSide.openCurves[0].where, "open path 0");
  EXPECT_EQ(densecorr::landmarkFileOf(slitSide).openPaths, slit.openPaths);
}

TEST(MarkupsLandmarks, PairedPointsSnapOntoTheMeshByTheUsualResolution)
{
  // Two triangles of a unit square; the landmarks lie at three of its
  // corners, one of them given in RAS.
  densecorr::TriangleMesh square;
  square.points.resize(4, 3);
  square.points << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  square.triangles.resize(2, 3);
  square.triangles << 0, 1, 2, 0, 2, 3;
  const auto source = parsed("name,x,y,z\na,0,0,0\nb,1,0,0.25\nc,0.9,0.9,0\n", csv, "s.csv");
  const auto target =
    parsed(markupsFile(fiducials("RAS",
             controlPoint("c", "[0, -1, 0]") + ", " + controlPoint("b", "[-1, -1, 0]") + ", " +
               controlPoint("a", "[0, 0, 0]"))),
      markups, "t.mrk.json");
  const LandmarkFile file = densecorr::pairMeshLandmarks(source, target);
  const auto onSource = densecorr::resolveLandmarks(file, densecorr::Side::Source, square, "s");
  const auto onTarget = densecorr::resolveLandmarks(file, densecorr::Side::Target, square, "t");
  EXPECT_EQ(onSource[0].vertex, 0);
  EXPECT_EQ(onSource[1].vertex, 1);
  EXPECT_FALSE(onSource[2].isVertex());
  EXPECT_EQ(onTarget[0].vertex, 0);
  EXPECT_EQ(onTarget[1].vertex, 2);
  EXPECT_EQ(onTarget[2].vertex, 3);
}

TEST(MarkupsLandmarks, WrittenFilesReadBackToTheLastBit)
{
  densecorr::MeshLandmarks landmarks;
  landmarks.fileName = "picked";
  landmarks.points = {{"tip, left", {0.1, 1.0 / 3.0, -2e-17}, "point 0"},
    {"say \"b\"", {1e300, -0.0, 7}, "point 1"}, {" c", {0, 1, 0}, "point 2"},
    {"d", {5, 5, 5}, "point 3"}};
  const auto roundTrip = [&](const densecorr::MeshLandmarks& written, MeshLandmarkFormat format)
  {
    return densecorr::parseMeshLandmarks(
      densecorr::formatMeshLandmarks(written, format, "out"), format, "out");
  };
  for (const auto format : {MeshLandmarkFormat::Csv, MeshLandmarkFormat::SlicerMarkups})
  {
    const auto read = roundTrip(landmarks, format);
    ASSERT_EQ(read.points.size(), landmarks.points.size());
    for (std::size_t i = 0; i < read.points.size(); ++i)
    {
      EXPECT_EQ(read.points[i].label, landmarks.points[i].label);
      EXPECT_EQ(read.points[i].position, landmarks.points[i].position);
    }
  }
  auto withCurve = landmarks;
  withCurve.closedCurves = {{{3, 0, 2}, "closed path 0"}};
  const auto read = roundTrip(withCurve, MeshLandmarkFormat::SlicerMarkups);
  ASSERT_EQ(read.closedCurves.size(), 1u);
  // The point list comes first (the free point), then the curve's points.
  ASSERT_EQ(read.points.size(), 4u);
  EXPECT_EQ(read.points[0].label, landmarks.points[1].label);
  std::vector<std::string> curve;
  for (const int point : read.closedCurves[0].points)
  {
    curve.push_back(read.points[point].label);
  }
  EXPECT_EQ(curve, (std::vector<std::string>{"d", "tip, left", " c"}));
  // An open curve from the closed one, and a branch from its tip: each a
  // "Curve" whose first control point has the label of where it starts.
  auto withSlit = withCurve;
  withSlit.points.push_back({"e", {1.0 / 7.0, 2, 3}, "point 4"});
  withSlit.points.push_back({"f", {4, 1e-310, 6}, "point 5"});
  withSlit.openCurves = {{{0, 1, 4}, "open path 0"}, {{4, 5}, "open path 1"}};
  const std::string slitText =
    densecorr::formatMeshLandmarks(withSlit, MeshLandmarkFormat::SlicerMarkups, "out");
  EXPECT_NE(slitText.find("\"type\": \"Curve\""), std::string::npos) << slitText;
  EXPECT_NE(slitText.find("\"name\": \"open path 1\""), std::string::npos) << slitText;
  const auto slitBack = densecorr::parseMeshLandmarks(slitText, markups, "out");
  // No point list: every point is on a curve.
  ASSERT_EQ(slitBack.points.size(), 6u);
  const auto curveLabels = [](const MeshLandmarks& from, const MeshLandmarks::Curve& curve)
  {
    std::vector<std::string> labels;
    for (const int point : curve.points)
    {
      labels.push_back(from.points[point].label);
    }
    return labels;
  };
  ASSERT_EQ(slitBack.openCurves.size(), 2u);
  ASSERT_EQ(slitBack.closedCurves.size(), 1u);
  for (std::size_t c = 0; c < 2; ++c)
  {
    EXPECT_EQ(
      curveLabels(slitBack, slitBack.openCurves[c]), curveLabels(withSlit, withSlit.openCurves[c]));
  }
  EXPECT_EQ(curveLabels(slitBack, slitBack.closedCurves[0]),
    curveLabels(withSlit, withSlit.closedCurves[0]));
  for (const auto& point : slitBack.points)
  {
    const auto original = std::find_if(withSlit.points.begin(), withSlit.points.end(),
      [&](const MeshLandmarks::Point& p) { return p.label == point.label; });
    ASSERT_NE(original, withSlit.points.end());
    EXPECT_EQ(point.position, original->position) << point.label;
  }
  // Written again, the points are numbered as read; from then on, the
  // same text.
  const std::string again =
    densecorr::formatMeshLandmarks(slitBack, MeshLandmarkFormat::SlicerMarkups, "out");
  EXPECT_EQ(densecorr::formatMeshLandmarks(
              densecorr::parseMeshLandmarks(again, markups, "out"), markups, "out"),
    again);
  try
  {
    densecorr::formatMeshLandmarks(withSlit, MeshLandmarkFormat::Csv, "o.csv");
    ADD_FAILURE() << "open paths written to a CSV";
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("o.csv: a CSV file has no"), std::string::npos);
  }
  withSlit.closedCurves.clear();
  EXPECT_THROW(densecorr::formatMeshLandmarks(withSlit, MeshLandmarkFormat::SlicerMarkups, "o"),
    densecorr::Error);
  withCurve.closedCurves.push_back({{1, 0, 2}, "closed path 1"});
  EXPECT_THROW(densecorr::formatMeshLandmarks(withCurve, MeshLandmarkFormat::SlicerMarkups, "o"),
    densecorr::Error);
  EXPECT_THROW(
    densecorr::formatMeshLandmarks(withCurve, MeshLandmarkFormat::Csv, "o"), densecorr::Error);
}
