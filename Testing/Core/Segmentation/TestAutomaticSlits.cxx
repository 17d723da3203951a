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

} // namespace
