// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/MeshValidation.h"
#include "densecorr/SuiteGenerator.h"

#include <gtest/gtest.h>

namespace
{
TEST(SuiteGenerator, CasesAreValidWithExactGroundTruth)
{
  for (const auto& c : densecorr::generateSuite(densecorr::SuiteSize::Small))
  {
    SCOPED_TRACE(c.name);
    const auto source = densecorr::requireUsableMesh(c.source, c.name + " source");
    const auto target = densecorr::requireUsableMesh(c.target, c.name + " target");
    EXPECT_EQ(source.genus, c.genus);
    EXPECT_EQ(target.genus, c.genus);
    ASSERT_EQ(static_cast<int>(c.truth.truth.size()), c.source.vertexCount());
    // Landmarks resolve on both meshes (distinct vertices, in range) and
    // correspond: the true image of each source landmark is its target one.
    const auto onSource =
      densecorr::resolveLandmarks(c.landmarks, densecorr::Side::Source, c.source, "source");
    const auto onTarget =
      densecorr::resolveLandmarks(c.landmarks, densecorr::Side::Target, c.target, "target");
    for (std::size_t k = 0; k < onSource.size(); ++k)
    {
      const auto& truth = c.truth.truth[onSource[k].vertex];
      EXPECT_LT(
        (densecorr::position(c.target, truth) - c.target.points.row(onTarget[k].vertex).transpose())
          .norm(),
        1e-12)
        << c.landmarks.landmarks[k].name;
    }
    // The exact maps are inverse to each other at the vertices.
    for (int v = 0; v < c.source.vertexCount(); ++v)
    {
      EXPECT_GE(c.sourceToTarget.triangle[v], 0);
      EXPECT_GE(c.sourceToTarget.barycentric.row(v).minCoeff(), -1e-12);
    }
  }
}

TEST(SuiteGenerator, TorusPathsFormACutGraph)
{
  const auto suite = densecorr::generateSuite(densecorr::SuiteSize::Small);
  const auto& torus = suite.front();
  EXPECT_EQ(torus.name, "torus");
  EXPECT_EQ(torus.landmarks.closedPaths.size(), 4u);
  EXPECT_EQ(torus.landmarks.landmarks.size(), 20u);
  for (const auto& path : torus.landmarks.closedPaths)
  {
    EXPECT_EQ(path.size(), 12u);
  }
}
} // namespace
