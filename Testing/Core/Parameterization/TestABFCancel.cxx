// SPDX-License-Identifier: GPL-3.0-or-later
// flattenABF's progress callback: a Cancelled it throws comes out at once,
// unchanged, and leaves nothing behind.
#include "SyntheticMeshes.h"
#include "densecorr/ABF.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
/// A bumpy square of cells x cells squares: one disk that ABF++ needs
/// several Newton iterations for.
densecorr::TriangleMesh bumpySquare(int cells)
{
  densecorr::TriangleMesh mesh = densecorr::testing::grid(cells, cells, 1.0 / cells);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    const double x = mesh.points(v, 0);
    const double y = mesh.points(v, 1);
    mesh.points(v, 2) = 0.25 * std::sin(3.0 * x) * std::cos(4.0 * y) + 0.1 * x * y;
  }
  return mesh;
}
} // namespace

TEST(ABFCancel, ProgressRisesToOneAndACancelStopsAtOnceLeavingNoState)
{
  const auto mesh = bumpySquare(30);
  densecorr::ABFOptions options;
  std::vector<double> reported;
  options.progress = [&](double fraction) { reported.push_back(fraction); };
  const auto plain = densecorr::flattenABF(mesh.points, mesh.triangles, options);
  ASSERT_GE(plain.iterations, 2) << "the test needs a mesh that takes Newton iterations";
  ASSERT_GT(reported.size(), 10u);
  for (std::size_t i = 0; i < reported.size(); ++i)
  {
    EXPECT_GE(reported[i], 0.0);
    EXPECT_LE(reported[i], 1.0);
    if (i > 0)
    {
      EXPECT_GE(reported[i], reported[i - 1]) << "call " << i;
    }
  }
  EXPECT_EQ(reported.back(), 1.0);

  const int calls = static_cast<int>(reported.size());
  for (const int cancelAt : {1, 2, calls / 3, calls / 2, calls - 1})
  {
    int seen = 0;
    int afterCancel = 0;
    densecorr::ABFOptions cancelling;
    cancelling.progress = [&](double)
    {
      if (seen >= cancelAt)
      {
        ++afterCancel;
      }
      if (++seen >= cancelAt)
      {
        throw densecorr::Cancelled();
      }
    };
    EXPECT_THROW(
      densecorr::flattenABF(mesh.points, mesh.triangles, cancelling), densecorr::Cancelled)
      << "cancelled at call " << cancelAt;
    EXPECT_EQ(seen, cancelAt);
    EXPECT_EQ(afterCancel, 0) << "the callback was called again after it threw";

    // Nothing is left behind: the next call flattens as the first did.
    const auto again = densecorr::flattenABF(mesh.points, mesh.triangles);
    EXPECT_EQ(again.iterations, plain.iterations);
    EXPECT_LT((again.uv - plain.uv).cwiseAbs().maxCoeff(), 1e-12);
  }
}
