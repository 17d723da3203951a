// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "densecorr/ClosestPoint.h"
#include "densecorr/Landmarks.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>

using densecorr::LandmarkFile;
using densecorr::LandmarkLocation;
using densecorr::Side;
using densecorr::SurfacePoint;

namespace
{
const std::string fileName = "pair.landmarks.json";

// FORMATS.md's example, verbatim.
const char* formatsExample = R"({
  "format": "densecorr-landmarks",
  "version": 1,
  "landmarks": [
    {"name": "head_top", "source": {"vertex": 1234}, "target": {"vertex": 88}},
    {"name": "r_hand",   "source": {"vertex": 5012}, "target": {"vertex": 4410}},
    {"name": "r_foot",   "source": {"vertex": 7001}, "target": {"face": 9120, "barycentric": [0.5, 0.5, 0.0]}},
    {"name": "l_foot",   "source": {"vertex": 7310}, "target": {"vertex": 6502}},
    {"name": "l_hand",   "source": {"vertex": 3120}, "target": {"vertex": 2977}},
    {"name": "nose",     "source": {"face": 77, "barycentric": [0.2, 0.3, 0.5]},
                         "target": {"point": [0.01, 1.62, 0.12]}}
  ],
  "closed_paths": [["head_top", "r_hand", "r_foot", "l_foot", "l_hand"]]
})";

/// A file with the given landmark list and trailing top-level members.
std::string document(const std::string& landmarks, const std::string& rest = "")
{
  return R"({"format": "densecorr-landmarks", "version": 1, "landmarks": [)" + landmarks + "]" +
    rest + "}";
}

/// Three plain landmarks a, b, c; `c` is given by the caller.
std::string withThird(const std::string& third, const std::string& rest = "")
{
  return document(R"({"name": "a", "source": {"vertex": 0}, "target": {"vertex": 1}},
                     {"name": "b", "source": {"vertex": 2}, "target": {"vertex": 3}},)" +
      third,
    rest);
}

std::string withPaths(const std::string& paths)
{
  return withThird(R"({"name": "c", "source": {"vertex": 4}, "target": {"vertex": 5}})",
    R"(, "closed_paths": )" + paths);
}

/// Landmarks a to h, closed paths `closed` and open paths `open`.
std::string withOpenPaths(
  const std::string& open, const std::string& closed = R"([["a", "b", "c"]])")
{
  std::string landmarks;
  for (const char* name : {"a", "b", "c", "d", "e", "f", "g", "h"})
  {
    landmarks += std::string(landmarks.empty() ? "" : ", ") + R"({"name": ")" + name +
      R"(", "source": {"point": [0, 0, 0]}, "target": {"point": [0, 0, 0]}})";
  }
  return document(landmarks, R"(, "closed_paths": )" + closed + R"(, "open_paths": )" + open);
}

/// Landmark c with the given target location.
std::string withTarget(const std::string& target)
{
  return withThird(R"({"name": "c", "source": {"vertex": 4}, "target": )" + target + "}");
}

std::string errorOf(const std::string& json)
{
  try
  {
    densecorr::parseLandmarks(json, fileName);
  }
  catch (const densecorr::Error& error)
  {
    return error.what();
  }
  return "(no error)";
}

struct BadCase
{
  const char* what;
  std::string json;
  std::vector<std::string> expected;
};

std::vector<BadCase> badCases()
{
  return {
    {"not JSON", "{\"format\": \"densecorr-landmarks\",\n  \"version\": 1,,\n}",
      {"pair.landmarks.json: not valid JSON", "line 2, column"}},
    {"not an object", "[1, 2]", {"expected a JSON object at the top level"}},
    {"missing format", R"({"version": 1, "landmarks": []})", {"missing key \"format\""}},
    {"wrong format", R"({"format": "densecorr-landmark", "version": 1, "landmarks": []})",
      {"\"format\" is \"densecorr-landmark\", expected \"densecorr-landmarks\""}},
    {"missing version", R"({"format": "densecorr-landmarks", "landmarks": []})",
      {"missing key \"version\""}},
    {"future version", R"({"format": "densecorr-landmarks", "version": 2, "landmarks": []})",
      {"\"version\" is 2, expected 1"}},
    {"version as text", R"({"format": "densecorr-landmarks", "version": "1", "landmarks": []})",
      {"\"version\" is \"1\""}},
    {"unknown top-level key", withPaths(R"([["a", "b", "c"]], "closedPaths": [])"),
      {"pair.landmarks.json: unknown key \"closedPaths\""}},
    {"duplicate top-level key", R"({"format": "densecorr-landmarks", "version": 1, "version": 1})",
      {"pair.landmarks.json: duplicate key \"version\""}},
    {"missing landmarks", R"({"format": "densecorr-landmarks", "version": 1})",
      {"missing key \"landmarks\""}},
    {"landmarks not an array",
      R"({"format": "densecorr-landmarks", "version": 1, "landmarks": {}})",
      {"\"landmarks\" must be an array"}},
    {"no landmarks", document(""), {"\"landmarks\" is empty"}},
    {"landmark not an object", withThird("7"), {"landmark 2: expected an object"}},
    {"unknown landmark key",
      withThird(R"({"name": "c", "source": {"vertex": 4}, "target": {"vertex": 5}, "sorce": 1})"),
      {"landmark \"c\": unknown key \"sorce\""}},
    {"missing name", withThird(R"({"source": {"vertex": 4}, "target": {"vertex": 5}})"),
      {"landmark 2: missing key \"name\""}},
    {"missing source", withThird(R"({"name": "c", "target": {"vertex": 5}})"),
      {"landmark \"c\": missing key \"source\""}},
    {"missing target", withThird(R"({"name": "c", "source": {"vertex": 5}})"),
      {"landmark \"c\": missing key \"target\""}},
    {"empty name", withThird(R"({"name": "", "source": {"vertex": 4}, "target": {"vertex": 5}})"),
      {"landmark 2: \"name\" must be a non-empty string"}},
    {"name not a string",
      withThird(R"({"name": 3, "source": {"vertex": 4}, "target": {"vertex": 5}})"),
      {"landmark 2: \"name\" must be a non-empty string, got 3"}},
    {"duplicate name",
      withThird(R"({"name": "a", "source": {"vertex": 4}, "target": {"vertex": 5}})"),
      {"landmark \"a\": duplicate \"name\": landmarks 0 and 2"}},
    {"location not an object", withTarget("5"),
      {"landmark \"c\" (target): expected an object with exactly one of"}},
    {"unknown location key", withTarget(R"({"vertx": 5})"),
      {"landmark \"c\" (target): unknown key \"vertx\""}},
    {"duplicate location key", withTarget(R"({"vertex": 5, "vertex": 6})"),
      {"landmark \"c\" (target): duplicate key \"vertex\""}},
    {"no location", withTarget("{}"), {"landmark \"c\" (target): no location"}},
    {"two locations", withTarget(R"({"vertex": 5, "point": [0, 0, 0]})"),
      {"landmark \"c\" (target): \"vertex\" and \"point\" both given"}},
    {"face without weights", withTarget(R"({"face": 5})"),
      {"landmark \"c\" (target): \"face\" needs \"barycentric\""}},
    {"weights without face", withTarget(R"({"vertex": 5, "barycentric": [1, 0, 0]})"),
      {"landmark \"c\" (target): \"barycentric\" is only allowed with \"face\""}},
    {"negative vertex", withTarget(R"({"vertex": -1})"),
      {"landmark \"c\" (target): \"vertex\" must be a non-negative integer, got -1"}},
    {"negative face", withTarget(R"({"face": -3, "barycentric": [1, 0, 0]})"),
      {"landmark \"c\" (target): \"face\" must be a non-negative integer, got -3"}},
    {"fractional index", withTarget(R"({"vertex": 2.5})"),
      {"\"vertex\" must be a non-negative integer, got 2.5"}},
    {"index written as a float", withTarget(R"({"vertex": 2.0})"),
      {"\"vertex\" must be a non-negative integer, got 2.0"}},
    {"index as text", withTarget(R"({"vertex": "2"})"),
      {"\"vertex\" must be a non-negative integer, got \"2\""}},
    {"index too large", withTarget(R"({"vertex": 30000000000})"),
      {"\"vertex\" 30000000000 is too large"}},
    {"two weights", withTarget(R"({"face": 1, "barycentric": [0.5, 0.5]})"),
      {"landmark \"c\" (target): \"barycentric\" must be an array of 3 numbers"}},
    {"weight not a number", withTarget(R"({"face": 1, "barycentric": ["1", 0, 0]})"),
      {"\"barycentric\" must be an array of 3 numbers, got [\"1\",0,0]"}},
    {"weight above 1", withTarget(R"({"face": 1, "barycentric": [1.25, -0.25, 0]})"),
      {"landmark \"c\" (target): barycentric weight 0 is 1.25, outside [0, 1]"}},
    {"negative weight", withTarget(R"({"face": 1, "barycentric": [0.5, 0.75, -0.25]})"),
      {"barycentric weight 2 is -0.25, outside [0, 1]"}},
    {"weights not summing to 1", withTarget(R"({"face": 1, "barycentric": [0.5, 0.3, 0.1]})"),
      {"pair.landmarks.json: landmark \"c\" (target): barycentric weights sum to 0.9, "
       "expected 1 (within 1e-6)"}},
    {"weights just outside the tolerance",
      withTarget(R"({"face": 1, "barycentric": [0.5, 0.5, 0.0000011]})"),
      {"barycentric weights sum to 1.0000011"}},
    {"point of two numbers", withTarget(R"({"point": [0, 1]})"),
      {"landmark \"c\" (target): \"point\" must be an array of 3 numbers"}},
    {"point overflowing to infinity", withTarget(R"({"point": [0, 1e999, 0]})"),
      {"pair.landmarks.json: not valid JSON: number overflow parsing '1e999'"}},
    {"point as text", withTarget(R"({"point": "0 0 0"})"),
      {"\"point\" must be an array of 3 numbers"}},
    {"source side named", withThird(R"({"name": "c", "source": {"vertex": -4}, "target": {}})"),
      {"landmark \"c\" (source): \"vertex\""}},
    {"paths not an array", withPaths(R"("a b c")"), {"\"closed_paths\" must be an array"}},
    {"path not an array", withPaths(R"([["a", "b", "c"], "abc"])"),
      {"closed path 1: expected an array of landmark names"}},
    {"path of indices", withPaths(R"([[0, 1, 2]])"),
      {"closed path 0: entry 0 must be a landmark name, got 0"}},
    {"path naming an unknown landmark", withPaths(R"([["a", "b", "c"], ["a", "b", "zz"]])"),
      {"closed path 1: entry 2 names \"zz\", which is not a landmark"}},
    {"landmark twice in a path", withPaths(R"([["a", "b", "a", "c"]])"),
      {"closed path 0: landmark \"a\" appears twice (entries 0 and 2)"}},
    {"path of two landmarks", withPaths(R"([["a", "b"]])"),
      {"closed path 0: has 2 landmarks, a closed path needs at least 3"}},
    {"empty path", withPaths(R"([[]])"), {"closed path 0: has 0 landmarks"}},
    {"open paths not an array", withOpenPaths(R"("a d")"), {"\"open_paths\" must be an array"}},
    {"open path not an array", withOpenPaths(R"([["a", "d"], "ae"])"),
      {"open path 1: expected an array of landmark names"}},
    {"open path of indices", withOpenPaths(R"([["a", 3]])"),
      {"open path 0: entry 1 must be a landmark name, got 3"}},
    {"open path naming an unknown landmark", withOpenPaths(R"([["a", "d"], ["b", "zz"]])"),
      {"open path 1: entry 1 names \"zz\", which is not a landmark"}},
    {"open path of one landmark", withOpenPaths(R"([["a", "d"], ["a"]])"),
      {"open path 1: has 1 landmarks, an open path needs at least 2"}},
    {"empty open path", withOpenPaths(R"([[]])"), {"open path 0: has 0 landmarks"}},
    {"landmark twice in an open path", withOpenPaths(R"([["a", "d", "e", "d"]])"),
      {"open path 0: landmark \"d\" appears twice (entries 1 and 3)"}},
    {"open path starting on no path", withOpenPaths(R"([["a", "d"], ["e", "f"]])"),
      {"open path 1: starts at \"e\", which is on no closed path and no earlier open path"}},
    {"open path starting on a later open path", withOpenPaths(R"([["e", "f"], ["a", "d", "e"]])"),
      {"open path 0: starts at \"e\", which is on no closed path and no earlier open path"}},
    {"open path running onto a closed path", withOpenPaths(R"([["a", "d", "b"]])"),
      {"open path 0: entry 2, \"b\", is on closed path 0: only an open path's first landmark"}},
    {"open path ending on a closed path", withOpenPaths(R"([["a", "b"]])"),
      {"open path 0: entry 1, \"b\", is on closed path 0"}},
    {"open paths sharing a later landmark", withOpenPaths(R"([["a", "d", "e"], ["b", "f", "e"]])"),
      {"open path 1: entry 2, \"e\", is on open path 0 too"}},
    {"open path through an earlier one's start",
      withOpenPaths(R"([["d", "e"], ["a", "d", "f"]])", R"([["a", "b", "c", "d"]])"),
      {"open path 1: entry 1, \"d\", is on closed path 0"}},
    {"open path without a closed path", withOpenPaths(R"([["a", "d"]])", "[]"),
      {"open path 0: there is no closed path"}},
  };
}

Eigen::Vector3d corner(const densecorr::TriangleMesh& mesh, int t, int k)
{
  return mesh.points.row(mesh.triangles(t, k)).transpose();
}

/// The closest point of mesh to q by testing every triangle, no pruning.
double referenceDistance(const densecorr::TriangleMesh& mesh, const Eigen::Vector3d& q)
{
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    const Eigen::Vector3d x = densecorr::closestPointOnTriangle(
      q, corner(mesh, t, 0), corner(mesh, t, 1), corner(mesh, t, 2));
    best = std::min(best, (x - q).norm());
  }
  return best;
}

LandmarkFile singleLandmarkFile(const LandmarkLocation& location)
{
  LandmarkFile file;
  file.fileName = fileName;
  file.landmarks.push_back({"only", location, location});
  return file;
}

std::string resolveError(const LandmarkFile& file, const densecorr::TriangleMesh& mesh)
{
  try
  {
    densecorr::resolveLandmarks(file, Side::Target, mesh, "bull.off");
  }
  catch (const densecorr::Error& error)
  {
    return error.what();
  }
  return "(no error)";
}

LandmarkLocation vertexLocation(int vertex)
{
  LandmarkLocation location;
  location.kind = LandmarkLocation::Kind::Vertex;
  location.surface.vertex = vertex;
  return location;
}

LandmarkLocation faceLocation(int face, const Eigen::Vector3d& weights)
{
  LandmarkLocation location;
  location.kind = LandmarkLocation::Kind::Face;
  location.surface.triangle = face;
  location.surface.barycentric = weights;
  return location;
}

LandmarkLocation pointLocation(const Eigen::Vector3d& point)
{
  LandmarkLocation location;
  location.kind = LandmarkLocation::Kind::Point;
  location.point = point;
  return location;
}
} // namespace

TEST(Landmarks, EveryBadFileNamesTheOffendingEntry)
{
  for (const BadCase& bad : badCases())
  {
    const std::string message = errorOf(bad.json);
    EXPECT_EQ(message.rfind(fileName + ": ", 0), 0u) << bad.what << ": " << message;
    for (const std::string& part : bad.expected)
    {
      EXPECT_NE(message.find(part), std::string::npos)
        << bad.what << ": expected \"" << part << "\" in\n  " << message;
    }
  }
}

TEST(Landmarks, FormatsExampleParses)
{
  const LandmarkFile file = densecorr::parseLandmarks(formatsExample, fileName);
  ASSERT_EQ(file.landmarks.size(), 6u);
  EXPECT_EQ(file.fileName, fileName);
  EXPECT_EQ(file.indexOf("nose"), 5);
  EXPECT_EQ(file.indexOf("tail"), -1);
  EXPECT_EQ(file.closedPaths, (std::vector<std::vector<int>>{{0, 1, 2, 3, 4}}));
  EXPECT_EQ(file.boundaryLandmarks(), (std::vector<bool>{true, true, true, true, true, false}));

  const auto& foot = file.landmarks[2];
  EXPECT_EQ(foot.name, "r_foot");
  EXPECT_EQ(foot.on(Side::Source).kind, LandmarkLocation::Kind::Vertex);
  EXPECT_EQ(foot.on(Side::Source).surface.vertex, 7001);
  EXPECT_EQ(foot.on(Side::Target).kind, LandmarkLocation::Kind::Face);
  EXPECT_EQ(foot.on(Side::Target).surface.triangle, 9120);
  EXPECT_EQ(foot.on(Side::Target).surface.barycentric, Eigen::Vector3d(0.5, 0.5, 0.0));
  const auto& nose = file.landmarks[5];
  EXPECT_EQ(nose.source.kind, LandmarkLocation::Kind::Face);
  EXPECT_EQ(nose.source.surface.barycentric, Eigen::Vector3d(0.2, 0.3, 0.5));
  EXPECT_EQ(nose.target.kind, LandmarkLocation::Kind::Point);
  EXPECT_EQ(nose.target.point, Eigen::Vector3d(0.01, 1.62, 0.12));
  EXPECT_STREQ(densecorr::sideName(Side::Source), "source");
  EXPECT_STREQ(densecorr::sideName(Side::Target), "target");
}

TEST(Landmarks, FormatsExampleResolvesOnAMeshBigEnough)
{
  // CGAL's man: 17495 points and 34986 triangles, more than the example needs.
  const auto mesh = densecorr::testing::cgalMesh("man");
  const LandmarkFile file = densecorr::parseLandmarks(formatsExample, fileName);
  for (const Side side : {Side::Source, Side::Target})
  {
    std::vector<double> snap;
    const auto points = densecorr::resolveLandmarks(file, side, mesh, "man.off", &snap);
    ASSERT_EQ(points.size(), 6u);
    ASSERT_EQ(snap.size(), 6u);
    for (int i = 0; i < 6; ++i)
    {
      const auto& location = file.landmarks[i].on(side);
      if (location.kind == LandmarkLocation::Kind::Point)
      {
        const Eigen::Vector3d x = densecorr::position(mesh, points[i]);
        EXPECT_NEAR((x - location.point).norm(), snap[i], 1e-12);
        EXPECT_NEAR(snap[i], referenceDistance(mesh, location.point), 1e-12);
      }
      else
      {
        EXPECT_EQ(snap[i], 0.0);
      }
    }
  }
  const auto target = densecorr::resolveLandmarks(file, Side::Target, mesh, "man.off");
  EXPECT_EQ(target[0].vertex, 88);
  EXPECT_EQ(target[2].vertex, -1);
  EXPECT_EQ(target[2].triangle, 9120);
  EXPECT_EQ(target[2].barycentric, Eigen::Vector3d(0.5, 0.5, 0.0));
}

TEST(Landmarks, ClosedPathsMayBeAbsentOrEmptyAndShareLandmarks)
{
  const std::string c = R"({"name": "c", "source": {"vertex": 4}, "target": {"vertex": 5}})";
  EXPECT_TRUE(densecorr::parseLandmarks(withThird(c), fileName).closedPaths.empty());
  EXPECT_TRUE(densecorr::parseLandmarks(withPaths("[]"), fileName).closedPaths.empty());
  const std::string two = withThird(c + R"(, {"name": "d", "source": {"point": [0, 0, 0]},
                                              "target": {"vertex": 9}})",
    R"(, "closed_paths": [["a", "b", "c"], ["c", "b", "d"]])");
  const LandmarkFile file = densecorr::parseLandmarks(two, fileName);
  EXPECT_EQ(file.closedPaths, (std::vector<std::vector<int>>{{0, 1, 2}, {2, 1, 3}}));
  // Weights within 1e-6 of summing to 1 are accepted as written.
  const auto loose = densecorr::parseLandmarks(
    withTarget(R"({"face": 1, "barycentric": [0.5, 0.5, 9e-7]})"), fileName);
  EXPECT_EQ(loose.landmarks[2].target.surface.barycentric[2], 9e-7);
}

TEST(Landmarks, OpenPathsAreOptionalAndHangOffTheClosedPathsAsTrees)
{
  // Absent or empty: as before open paths existed.
  EXPECT_TRUE(densecorr::parseLandmarks(formatsExample, fileName).openPaths.empty());
  EXPECT_TRUE(densecorr::parseLandmarks(withOpenPaths("[]"), fileName).openPaths.empty());
  // A slit from a closed landmark, a branch from its middle, a second slit
  // from the same closed landmark, and one that goes on from a tip.
  const LandmarkFile file = densecorr::parseLandmarks(
    withOpenPaths(R"([["a", "d", "e"], ["d", "f"], ["a", "g"], ["e", "h"]])"), fileName);
  EXPECT_EQ(file.openPaths, (std::vector<std::vector<int>>{{0, 3, 4}, {3, 5}, {0, 6}, {4, 7}}));
  EXPECT_EQ(file.closedPaths, (std::vector<std::vector<int>>{{0, 1, 2}}));
  // Slits may start on any of several closed paths.
  const LandmarkFile two = densecorr::parseLandmarks(
    withOpenPaths(R"([["c", "d"], ["f", "g", "h"]])", R"([["a", "b", "c"], ["a", "e", "f"]])"),
    fileName);
  EXPECT_EQ(two.openPaths, (std::vector<std::vector<int>>{{2, 3}, {5, 6, 7}}));
}

TEST(Landmarks, OpenPathsMakeBoundaryLandmarks)
{
  const LandmarkFile file =
    densecorr::parseLandmarks(withOpenPaths(R"([["b", "d", "e"]])"), fileName);
  EXPECT_EQ(file.openPaths, (std::vector<std::vector<int>>{{1, 3, 4}}));
  // FORMATS.md's example with its slit from the right hand to the nose.
  std::string example = formatsExample;
  example.insert(example.rfind(']') + 1, R"(, "open_paths": [["r_hand", "nose"]])");
  const LandmarkFile slit = densecorr::parseLandmarks(example, fileName);
  EXPECT_EQ(slit.openPaths, (std::vector<std::vector<int>>{{1, 5}}));
  EXPECT_EQ(slit.boundaryLandmarks(), std::vector<bool>(6, true));
  // a, b, c on the closed path, d and e on the slit, f, g, h interior.
  EXPECT_EQ(file.boundaryLandmarks(),
    (std::vector<bool>{true, true, true, true, true, false, false, false}));
}

TEST(Landmarks, WriteThenReadRoundTripsExactly)
{
  LandmarkFile file = densecorr::parseLandmarks(formatsExample, fileName);
  // Doubles that need all 17 digits, and extremes of the range.
  file.landmarks[0].target = faceLocation(3, Eigen::Vector3d(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0));
  file.landmarks[1].source = pointLocation(Eigen::Vector3d(0.1, -1e-300, 1.7976931348623157e308));
  file.landmarks[3].name = "quote \" and \\ and ünïcode";
  file.closedPaths.push_back({5, 0, 1});
  const std::string path = densecorr::testing::outputPath("roundtrip.landmarks.json");
  densecorr::writeLandmarks(file, path);
  const LandmarkFile back = densecorr::readLandmarks(path);
  EXPECT_EQ(back.fileName, path);
  ASSERT_EQ(back.landmarks.size(), file.landmarks.size());
  for (std::size_t i = 0; i < file.landmarks.size(); ++i)
  {
    EXPECT_EQ(back.landmarks[i].name, file.landmarks[i].name);
    for (const Side side : {Side::Source, Side::Target})
    {
      const LandmarkLocation& a = file.landmarks[i].on(side);
      const LandmarkLocation& b = back.landmarks[i].on(side);
      EXPECT_EQ(a.kind, b.kind) << i;
      EXPECT_EQ(a.surface.vertex, b.surface.vertex) << i;
      EXPECT_EQ(a.surface.triangle, b.surface.triangle) << i;
      EXPECT_EQ(a.surface.barycentric, b.surface.barycentric) << i;
      EXPECT_EQ(a.point, b.point) << i;
    }
  }
  EXPECT_EQ(back.closedPaths, file.closedPaths);

  // Writing what was read gives the same bytes.
  const std::string again = densecorr::testing::outputPath("roundtrip2.landmarks.json");
  densecorr::writeLandmarks(back, again);
  const auto bytes = [](const std::string& p)
  {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(path), bytes(again));
}

TEST(Landmarks, OpenPathsRoundTripAndAreWrittenOnlyWhenThere)
{
  LandmarkFile file = densecorr::parseLandmarks(formatsExample, fileName);
  // Without open paths the text has no "open_paths": a file as before.
  EXPECT_EQ(densecorr::formatLandmarks(file, fileName).find("open_paths"), std::string::npos);
  file.landmarks.push_back({"r_elbow", pointLocation(Eigen::Vector3d(0.1, 1.0 / 3.0, -2e-17)),
    faceLocation(9, Eigen::Vector3d(0.25, 0.5, 0.25))});
  file.landmarks.push_back({"r_wrist", vertexLocation(42), vertexLocation(43)});
  // A slit from a closed landmark (r_hand) to the nose, and a branch from it.
  file.openPaths = {{1, 6, 5}, {6, 7}};
  const std::string text = densecorr::formatLandmarks(file, fileName);
  EXPECT_NE(text.find("\"open_paths\": [\n    [\"r_hand\",\"r_elbow\",\"nose\"],\n    "
                      "[\"r_elbow\",\"r_wrist\"]\n  ]\n}\n"),
    std::string::npos)
    << text;
  const std::string path = densecorr::testing::outputPath("openpaths.landmarks.json");
  densecorr::writeLandmarks(file, path);
  const LandmarkFile back = densecorr::readLandmarks(path);
  EXPECT_EQ(back.openPaths, file.openPaths);
  EXPECT_EQ(back.closedPaths, file.closedPaths);
  for (const Side side : {Side::Source, Side::Target})
  {
    EXPECT_TRUE(densecorr::sameSide(back, file, side));
  }
  // Writing what was read gives the same bytes.
  EXPECT_EQ(densecorr::formatLandmarks(back, path), text);
}

TEST(Landmarks, WriterRejectsAnInvalidOpenPathAsTheReaderDoes)
{
  const std::string path = densecorr::testing::outputPath("refused-open.landmarks.json");
  std::remove(path.c_str());
  const auto writeError = [&](const LandmarkFile& file)
  {
    try
    {
      densecorr::writeLandmarks(file, path);
    }
    catch (const densecorr::Error& error)
    {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  const LandmarkFile example = densecorr::parseLandmarks(formatsExample, fileName);
  LandmarkFile file = example;
  file.openPaths = {{5, 1}}; // from the interior nose onto the closed path
  EXPECT_EQ(writeError(file),
    path +
      ": open path 0: starts at \"nose\", which is on no closed path and no earlier open "
      "path: an open path starts on the closed paths or on an open path before it");
  file.openPaths = {{1, 5}, {0, 5}};
  EXPECT_EQ(
    writeError(file).rfind(path + ": open path 1: entry 1, \"nose\", is on open path 0 too", 0),
    0u);
  file.openPaths = {{1}};
  EXPECT_EQ(writeError(file).rfind(path + ": open path 0: has 1 landmarks", 0), 0u);
  file.openPaths = {{1, 5, 5}};
  EXPECT_EQ(writeError(file).rfind(path + ": open path 0: landmark \"nose\" appears twice", 0), 0u);
  file.openPaths = {{1, 17}};
  EXPECT_EQ(writeError(file).rfind(path + ": open path 0: refers to landmark index 17", 0), 0u);
  file = example;
  file.closedPaths.clear();
  file.openPaths = {{1, 5}};
  EXPECT_EQ(writeError(file).rfind(path + ": open path 0: there is no closed path", 0), 0u);
  EXPECT_FALSE(std::ifstream(path).good());
}

TEST(Landmarks, WriterRefusesWhatTheReaderWouldRejectAndWritesNothing)
{
  const std::string path = densecorr::testing::outputPath("refused.landmarks.json");
  std::remove(path.c_str());
  LandmarkFile file = densecorr::parseLandmarks(formatsExample, fileName);
  file.landmarks[4].name = "r_hand";
  try
  {
    densecorr::writeLandmarks(file, path);
    FAIL() << "a duplicate name was written";
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_NE(
      std::string(error.what()).find(path + ": landmark \"r_hand\": duplicate"), std::string::npos)
      << error.what();
  }
  EXPECT_FALSE(std::ifstream(path).good());

  file = densecorr::parseLandmarks(formatsExample, fileName);
  file.closedPaths[0].push_back(17);
  EXPECT_THROW(densecorr::writeLandmarks(file, path), densecorr::Error);
  file = densecorr::parseLandmarks(formatsExample, fileName);
  file.landmarks[5].target.point[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(densecorr::writeLandmarks(file, path), densecorr::Error);
  EXPECT_FALSE(std::ifstream(path).good());
}

TEST(Landmarks, ReadingAMissingFileNamesIt)
{
  try
  {
    densecorr::readLandmarks("/nonexistent/pair.landmarks.json");
    FAIL();
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_EQ(std::string(error.what()), "/nonexistent/pair.landmarks.json: cannot open file");
  }
  try
  {
    densecorr::readLandmarks(densecorr::testing::outputPath(""));
    FAIL();
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_NE(
      std::string(error.what()).find(": is a directory, not a landmark file"), std::string::npos)
      << error.what();
  }
}

TEST(ResolveLandmarks, VertexAndFaceLocations)
{
  const auto mesh = densecorr::testing::cgalMesh("bull");
  LandmarkFile file = singleLandmarkFile(vertexLocation(100));
  file.landmarks.push_back({"face", faceLocation(40, {0.2, 0.3, 0.5}), vertexLocation(0)});
  // Weights off by 5e-7 are rescaled; a unit weight is a vertex.
  file.landmarks.push_back({"loose", faceLocation(41, {0.5, 0.5, 5e-7}), vertexLocation(1)});
  file.landmarks.push_back({"corner", faceLocation(42, {0, 1, 0}), vertexLocation(2)});
  std::vector<double> snap;
  const auto points = densecorr::resolveLandmarks(file, Side::Source, mesh, "bull.off", &snap);
  EXPECT_EQ(snap, std::vector<double>(4, 0.0));
  const SurfacePoint& v = points[0];
  EXPECT_EQ(v.vertex, 100);
  ASSERT_GE(v.triangle, 0);
  int k = 0;
  while (k < 3 && mesh.triangles(v.triangle, k) != 100)
  {
    ++k;
  }
  ASSERT_LT(k, 3);
  EXPECT_EQ(v.barycentric, Eigen::Vector3d::Unit(k));
  EXPECT_EQ(points[1].vertex, -1);
  EXPECT_EQ(points[1].triangle, 40);
  EXPECT_EQ(points[1].barycentric, Eigen::Vector3d(0.2, 0.3, 0.5));
  EXPECT_NEAR(points[2].barycentric.sum(), 1.0, 1e-15);
  EXPECT_EQ(points[3].vertex, mesh.triangles(42, 1));
  EXPECT_EQ(points[3].triangle, 42);
}

TEST(ResolveLandmarks, PointsSnapToTheRightTriangle)
{
  const auto mesh = densecorr::testing::cgalMesh("bull");
  const double scale = (mesh.points.colwise().maxCoeff() - mesh.points.colwise().minCoeff()).norm();
  LandmarkFile file;
  file.fileName = fileName;
  // Just off the centroid of a few triangles, along their normals.
  const std::vector<int> triangles = {0, 1234, 5000, 12000};
  const double offset = 1e-4 * scale;
  for (const int t : triangles)
  {
    const Eigen::Vector3d a = corner(mesh, t, 0), b = corner(mesh, t, 1), c = corner(mesh, t, 2);
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    const Eigen::Vector3d q = (a + b + c) / 3.0 + offset * normal;
    file.landmarks.push_back({"t" + std::to_string(t), pointLocation(q), pointLocation(q)});
  }
  std::vector<double> snap;
  const auto points = densecorr::resolveLandmarks(file, Side::Target, mesh, "bull.off", &snap);
  for (std::size_t i = 0; i < triangles.size(); ++i)
  {
    EXPECT_EQ(points[i].triangle, triangles[i]);
    EXPECT_EQ(points[i].vertex, -1);
    EXPECT_TRUE(points[i].barycentric.isApprox(Eigen::Vector3d::Constant(1.0 / 3.0), 1e-9));
    EXPECT_NEAR(snap[i], offset, 1e-9 * scale);
  }
}

TEST(ResolveLandmarks, SnappingMatchesABruteForceReference)
{
  // Inside, near and far from the surface; far points may share a snap.
  const auto mesh = densecorr::testing::cgalMesh("bull");
  const Eigen::Vector3d low = mesh.points.colwise().minCoeff().transpose();
  const Eigen::Vector3d high = mesh.points.colwise().maxCoeff().transpose();
  const double scale = (high - low).norm();
  std::mt19937 random(3);
  std::normal_distribution<double> gaussian;
  std::vector<Eigen::Vector3d> queries;
  for (const double spread : {0.1, 0.5, 3.0})
  {
    for (int i = 0; i < 10; ++i)
    {
      queries.push_back((low + high) / 2.0 +
        spread * scale * Eigen::Vector3d(gaussian(random), gaussian(random), gaussian(random)));
    }
  }
  std::vector<double> distances;
  const auto points = densecorr::closestSurfacePoints(mesh, queries, &distances);
  ASSERT_EQ(points.size(), queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i)
  {
    EXPECT_NEAR(distances[i], referenceDistance(mesh, queries[i]), 1e-12 * scale) << i;
    EXPECT_NEAR(
      (densecorr::position(mesh, points[i]) - queries[i]).norm(), distances[i], 1e-12 * scale)
      << i;
  }
}

TEST(ResolveLandmarks, SnappingOntoACornerGivesAVertex)
{
  const auto mesh = densecorr::testing::cgalMesh("bull");
  const Eigen::Vector3d far = 10.0 * mesh.points.colwise().maxCoeff().transpose();
  const auto points = densecorr::closestSurfacePoints(mesh, {far});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_GE(points[0].vertex, 0);
}

TEST(ResolveLandmarks, OutOfRangeAndUnreferencedIndicesNameTheLandmark)
{
  const auto mesh = densecorr::testing::cgalMesh("bull");
  EXPECT_EQ(resolveError(singleLandmarkFile(vertexLocation(6200)), mesh),
    "pair.landmarks.json: landmark \"only\" (target): vertex 6200 is out of range: bull.off "
    "has 6200 points");
  EXPECT_EQ(resolveError(singleLandmarkFile(faceLocation(12396, {1, 0, 0})), mesh),
    "pair.landmarks.json: landmark \"only\" (target): face 12396 is out of range: bull.off has "
    "12396 triangles");
  auto withExtraPoint = mesh;
  withExtraPoint.points.conservativeResize(mesh.vertexCount() + 1, 3);
  withExtraPoint.points.row(mesh.vertexCount()).setZero();
  EXPECT_EQ(resolveError(singleLandmarkFile(vertexLocation(6200)), withExtraPoint),
    "pair.landmarks.json: landmark \"only\" (target): vertex 6200 is used by no triangle of "
    "bull.off");
}

TEST(ResolveLandmarks, TwoLandmarksOnOnePointAreAnError)
{
  const auto mesh = densecorr::testing::cgalMesh("bull");
  const int v = mesh.triangles(7, 2);
  LandmarkFile file = singleLandmarkFile(vertexLocation(v));
  file.landmarks.push_back({"other", vertexLocation(0), faceLocation(7, {0, 0, 1})});
  EXPECT_NO_THROW(densecorr::resolveLandmarks(file, Side::Source, mesh, "bull.off"));
  const std::string message = resolveError(file, mesh);
  EXPECT_NE(message.find("landmark \"other\" (target): resolves to the same point of bull.off as "
                         "landmark \"only\""),
    std::string::npos)
    << message;
  // The middle of an edge, named from either of its triangles.
  const int a = mesh.triangles(7, 0), b = mesh.triangles(7, 1);
  int twin = -1, ka = -1, kb = -1;
  for (int t = 0; t < mesh.triangleCount() && twin < 0; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (t != 7 && mesh.triangles(t, k) == b && mesh.triangles(t, (k + 1) % 3) == a)
      {
        twin = t;
        kb = k;
        ka = (k + 1) % 3;
      }
    }
  }
  ASSERT_GE(twin, 0);
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  half[ka] = half[kb] = 0.5;
  file.landmarks[0].target = faceLocation(7, {0.5, 0.5, 0});
  file.landmarks[1].target = faceLocation(twin, half);
  EXPECT_NE(resolveError(file, mesh).find("resolves to the same point"), std::string::npos);
}

// Hostile files (issue 11): each ends in an error that names the entry, not
// in a crash, a stack overflow or minutes of work.

TEST(ResolveLandmarks, APointFarFromTheMeshIsAnErrorNotACrash)
{
  const auto mesh = densecorr::testing::cgalMesh("bull");
  for (const double far : {1e300, -1e300, 1e6})
  {
    const std::string message =
      resolveError(singleLandmarkFile(pointLocation(Eigen::Vector3d(far, 0.0, 0.0))), mesh);
    EXPECT_NE(message.find("landmark \"only\" (target): point ("), std::string::npos) << message;
    EXPECT_NE(message.find("must lie on or near the surface"), std::string::npos) << message;
  }
  // Within ten diagonals it is snapped as before.
  const Eigen::Vector3d near = 5.0 * mesh.points.colwise().maxCoeff().transpose();
  EXPECT_EQ(resolveError(singleLandmarkFile(pointLocation(near)), mesh), "(no error)");
}

TEST(Landmarks, DeepNestingIsRejectedBeforeItIsBuilt)
{
  const std::string deep = std::string(75000, '[') + std::string(75000, ']');
  const std::string message =
    errorOf(document(R"({"name": "a", "source": )" + deep + R"(, "target": {"vertex": 0}})"));
  EXPECT_EQ(message,
    "pair.landmarks.json: line 1: arrays and objects nested more than 64 levels deep (a landmark "
    "file needs 4)");
  // Brackets inside strings are text, not nesting.
  const std::string name = std::string(100, '[') + "\\\"" + std::string(100, '{');
  EXPECT_EQ(errorOf(withThird(R"({"name": ")" + name + R"(", "source": {"vertex": 4},
                               "target": {"vertex": 5}})")),
    "(no error)");
}

TEST(Landmarks, ManyLandmarksAreCheckedInOnePass)
{
  // 20k landmarks and a path through all of them: the name checks used to
  // compare every pair (27 s to reject 100k; bin/BenchmarkLandmarks gives
  // the figures now).
  const int count = 20000;
  std::string list, path;
  for (int i = 0; i < count; ++i)
  {
    const std::string name = "l" + std::to_string(i);
    list += std::string(i ? "," : "") + R"({"name": ")" + name + R"(", "source": {"vertex": )" +
      std::to_string(i) + R"(}, "target": {"vertex": )" + std::to_string(i) + "}}";
    path += std::string(i ? ",\"" : "\"") + name + "\"";
  }
  const auto file =
    densecorr::parseLandmarks(document(list, R"(, "closed_paths": [[)" + path + "]]"), fileName);
  ASSERT_EQ(file.landmarks.size(), static_cast<std::size_t>(count));
  ASSERT_EQ(file.closedPaths.size(), 1u);
  EXPECT_EQ(file.closedPaths[0][count - 1], count - 1);
  EXPECT_EQ(errorOf(document(list + R"(,{"name": "l5", "source": {"vertex": 0},
                                       "target": {"vertex": 0}})")),
    "pair.landmarks.json: landmark \"l5\": duplicate \"name\": landmarks 5 and 20000 are both "
    "called \"l5\"");
  EXPECT_EQ(errorOf(document(list, R"(, "closed_paths": [[)" + path + R"(, "l7"]])")),
    "pair.landmarks.json: closed path 0: landmark \"l7\" appears twice (entries 7 and 20000); a "
    "landmark may appear at most once within a path");
}

TEST(ResolveLandmarks, ManyDistinctLandmarksResolveAndACoincidentOneIsFound)
{
  const auto mesh = densecorr::testing::cgalMesh("bull");
  LandmarkFile file;
  file.fileName = fileName;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    file.landmarks.push_back({"v" + std::to_string(v), vertexLocation(v), vertexLocation(v)});
  }
  EXPECT_EQ(resolveError(file, mesh), "(no error)");
  file.landmarks.push_back({"again", vertexLocation(0), vertexLocation(4321)});
  const std::string message = resolveError(file, mesh);
  EXPECT_NE(message.find("landmark \"again\" (target): resolves to the same point of bull.off as "
                         "landmark \"v4321\""),
    std::string::npos)
    << message;
}

TEST(Landmarks, SameSideComparesOneSideOnly)
{
  const std::string text = R"({"format": "densecorr-landmarks", "version": 1, "landmarks": [
    {"name": "a", "source": {"vertex": 1}, "target": {"vertex": 5}},
    {"name": "b", "source": {"face": 2, "barycentric": [0.5, 0.5, 0]}, "target": {"vertex": 6}},
    {"name": "c", "source": {"point": [1, 2, 3]}, "target": {"vertex": 7}}],
    "closed_paths": [["a", "b", "c"]]})";
  const auto first = densecorr::parseLandmarks(text, "one.json");
  auto second = densecorr::parseLandmarks(text, "two.json");
  second.landmarks[0].target.surface.vertex = 9;
  EXPECT_TRUE(densecorr::sameSide(first, second, densecorr::Side::Source));
  EXPECT_FALSE(densecorr::sameSide(first, second, densecorr::Side::Target));
  for (const auto& change :
    std::vector<std::function<void(densecorr::LandmarkFile&)>>{[](densecorr::LandmarkFile& f)
      { f.landmarks[2].source.point.z() = 3.0000000001; },
      [](densecorr::LandmarkFile& f) { f.landmarks[1].source.surface.barycentric[0] = 0.4; },
      [](densecorr::LandmarkFile& f) { f.landmarks[0].name = "z"; },
      [](densecorr::LandmarkFile& f) {
        f.closedPaths[0] = {0, 2, 1};
      },
      [](densecorr::LandmarkFile& f) {
        f.openPaths = {{0, 1}};
      },
      [](densecorr::LandmarkFile& f) { f.landmarks.pop_back(); }})
  {
    auto changed = first;
    change(changed);
    EXPECT_FALSE(densecorr::sameSide(first, changed, densecorr::Side::Source));
  }
}
