// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"

#include "densecorr/AutomaticSlits.h"
#include "densecorr/FlattenParts.h"
#include "densecorr/SegmentMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace
{
using namespace densecorr;
namespace dt = densecorr::testing;

/// One side cut and flattened, as automaticSlits() takes it.
SegmentedMesh flattened(const std::string& mesh, const LandmarkFile& file)
{
  const auto input = dt::cgalMesh(mesh);
  auto segmentation = segmentMesh(input, makeCutInput(file, Side::Source, input, mesh), {}, mesh);
  const auto flat = flattenParts(
    segmentation.mesh.position, segmentation.mesh.triangles, segmentation.mesh.partOfTriangle);
  applyFlattening(flat, segmentation.mesh);
  return segmentation.mesh;
}

TEST(AutomaticSlits, EveryShrunkTipGetsASlitFromACutAndNothingElseDoes)
{
  // CGAL's man with the loop round wrists and ankles: the hands and feet are
  // inside one part, and their tips (middle fingers, toes) shrink to nothing.
  const auto file = readLandmarks(dt::testingDataPath("man_homer_wrists_fingers.landmarks.json"));
  const SegmentedMesh mesh = flattened("man", file);
  const SlitOptions options;
  const auto slits = automaticSlits(mesh, file, options);
  std::set<std::string> tips;
  const auto onPath = file.boundaryLandmarks();
  for (const auto& slit : slits)
  {
    ASSERT_GE(slit.path.size(), 2u);
    tips.insert(file.landmarks[slit.path.back()].name);
    EXPECT_LT(slit.tipAreaScale, options.areaScale);
    // Starts on the closed path (nothing else is a boundary here yet).
    EXPECT_TRUE(onPath[slit.path.front()]);
  }
  const std::set<std::string> expected{
    "right_fingertip", "left_fingertip", "right_toe", "left_toe"};
  EXPECT_EQ(tips, expected);
  // The nose is inside too, but the head flattens without shrinking it.
  SlitOptions strict;
  strict.areaScale = 0.0;
  EXPECT_TRUE(automaticSlits(mesh, file, strict).empty());
  // The slits, once in the file, are boundary landmarks and need no more.
  const auto slit = withSlits(file, slits);
  EXPECT_EQ(slit.openPaths.size(), slits.size());
  EXPECT_NE(describeSlits(file, slits).find("'right_toe'"), std::string::npos);
}

TEST(AutomaticSlits, TheTailAndBothHornsOfTheCowGetSlits)
{
  // The cow cut round the hooves, the tail, horns, ears and muzzle inside:
  // the tail's tip shrinks below what double precision keeps.
  auto file = readLandmarks(dt::testingDataPath("cow_bull_horns.landmarks.json"));
  const SegmentedMesh mesh = flattened("cow", file);
  const auto slits = automaticSlits(mesh, file);
  const int tail = file.indexOf("tail");
  const auto toTail = std::find_if(
    slits.begin(), slits.end(), [&](const AutomaticSlit& s) { return s.path.back() == tail; });
  ASSERT_NE(toTail, slits.end());
  EXPECT_LT(toTail->tipAreaScale, 1e-12);
  const auto horns = std::count_if(slits.begin(), slits.end(),
    [&](const AutomaticSlit& s)
    {
      const std::string tip = file.landmarks[s.path.back()].name;
      return tip == "horn_a" || tip == "horn_b";
    });
  EXPECT_EQ(horns, 2);
}

TEST(AutomaticSlits, TheTipsOfProtrusionsWithoutALandmarkAreNamed)
{
  // The cow cut round the hooves with no landmark at the horns or ears:
  // their tips are named, as the points a person picked for them in
  // cow_bull_horns; the tail and muzzle shrink too, but carry landmarks.
  const auto hooves = readLandmarks(dt::testingDataPath("cow_bull_hooves.landmarks.json"));
  const SegmentedMesh mesh = flattened("cow", hooves);
  const SlitOptions options;
  std::vector<UnlabelledTip> tips;
  for (const PartIndex& part : indexParts(mesh, "cow"))
  {
    const auto found = unlabelledTips(mesh, part, options.areaScale);
    EXPECT_TRUE(std::is_sorted(found.begin(), found.end(),
      [](const UnlabelledTip& a, const UnlabelledTip& b) { return a.areaScale < b.areaScale; }));
    tips.insert(tips.end(), found.begin(), found.end());
  }
  const auto points = dt::cgalMesh("cow").points;
  const double size = (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
  const auto horns = readLandmarks(dt::testingDataPath("cow_bull_horns.landmarks.json"));
  for (const std::string name : {"horn_a", "horn_b", "ear_a", "ear_b"})
  {
    const int picked = horns.landmarks[horns.indexOf(name)].source.surface.vertex;
    const bool named = std::any_of(tips.begin(), tips.end(),
      [&](const UnlabelledTip& tip)
      { return (points.row(tip.inputPoint) - points.row(picked)).norm() < 0.02 * size; });
    EXPECT_TRUE(named) << name;
  }
  for (const UnlabelledTip& tip : tips)
  {
    ASSERT_GE(tip.inputPoint, 0);
    EXPECT_LT(tip.areaScale, options.areaScale);
    for (const auto& landmark : hooves.landmarks)
    {
      EXPECT_GT((points.row(tip.inputPoint) - points.row(landmark.source.surface.vertex)).norm(),
        0.02 * size)
        << landmark.name;
    }
  }
  // Once every tip carries a landmark, none is left to name.
  const SegmentedMesh labelled = flattened("cow", horns);
  for (const PartIndex& part : indexParts(labelled, "cow"))
  {
    for (const UnlabelledTip& tip : unlabelledTips(labelled, part, options.areaScale))
    {
      for (const std::string name : {"horn_a", "horn_b"})
      {
        const int picked = horns.landmarks[horns.indexOf(name)].source.surface.vertex;
        EXPECT_GT((points.row(tip.inputPoint) - points.row(picked)).norm(), 0.02 * size) << name;
      }
    }
  }
  EXPECT_TRUE(describeUnlabelledTips({}, "source").empty());
  EXPECT_NE(describeUnlabelledTips(tips, "source").find("source points "), std::string::npos);
}

} // namespace
