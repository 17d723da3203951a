// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/Geometry.h"

#include <gtest/gtest.h>

#include <cmath>

using densecorr::isCounterClockwise;
using Eigen::Vector2d;

namespace
{
densecorr::Triangles oneTriangle()
{
  densecorr::Triangles F(1, 3);
  F << 0, 1, 2;
  return F;
}

densecorr::Points2 corners(const Vector2d& a, const Vector2d& b, const Vector2d& c)
{
  densecorr::Points2 uv(3, 2);
  uv << a.transpose(), b.transpose(), c.transpose();
  return uv;
}
} // namespace

TEST(Geometry, PiIsTheDoubleNearestToPi)
{
  EXPECT_EQ(densecorr::pi, std::acos(-1.0));
}

TEST(Geometry, CrossIsPositiveCounterClockwiseForRowsAndColumns)
{
  EXPECT_EQ(densecorr::cross(Vector2d(1, 0), Vector2d(0, 1)), 1.0);
  EXPECT_EQ(densecorr::cross(Vector2d(0, 1), Vector2d(1, 0)), -1.0);
  EXPECT_EQ(densecorr::cross(Eigen::RowVector2d(2, 0), Eigen::RowVector2d(1, 3)), 6.0);
  EXPECT_EQ(densecorr::cross(Vector2d(1, 1), Vector2d(2, 2)), 0.0);
}

TEST(Geometry, SignedAreaIsPositiveForCounterClockwiseCorners)
{
  const densecorr::Triangles F = oneTriangle();
  EXPECT_EQ(densecorr::signedArea(F, corners({0, 0}, {2, 0}, {0, 1}), 0), 1.0);
  EXPECT_EQ(densecorr::signedArea(F, corners({0, 0}, {0, 1}, {2, 0}), 0), -1.0);
  // The corners are taken in the order F lists them, not in the order of uv.
  densecorr::Triangles reversed(1, 3);
  reversed << 0, 2, 1;
  EXPECT_EQ(densecorr::signedArea(reversed, corners({0, 0}, {2, 0}, {0, 1}), 0), -1.0);
  EXPECT_EQ(densecorr::signedArea(F, corners({0, 0}, {1, 1}, {3, 3}), 0), 0.0);
}

TEST(Geometry, ExactlyCollinearCornersAreNeverCounterClockwise)
{
  EXPECT_FALSE(isCounterClockwise({0, 0}, {1, 1}, {2, 2}));
  EXPECT_FALSE(isCounterClockwise({0, 0}, {2, 2}, {1, 1}));
  EXPECT_FALSE(isCounterClockwise({0.1, 0.3}, {0.1, 0.3}, {5, -1}));
  EXPECT_FALSE(isCounterClockwise({3, 3}, {3, 3}, {3, 3}));
  EXPECT_TRUE(isCounterClockwise({0, 0}, {1, 0}, {0, 1}));
  EXPECT_FALSE(isCounterClockwise({0, 0}, {0, 1}, {1, 0}));
}

TEST(Geometry, NearlyCollinearCornersGetTheirTrueOrientation)
{
  // Kettner et al., "Classroom examples of robustness problems in geometric
  // computations": p a few units in the last place off the line y = x
  // through q and r. Exactly, orientation(p, q, r) has the sign of
  // p.y - p.x (it is 12 (p.y - p.x)); evaluated in doubles, the differences
  // q - p and r - p round p's offsets away and the sign comes out wrong or
  // zero for many of these p.
  const Vector2d q(12, 12), r(24, 24);
  const double ulp = std::ldexp(1.0, -53);
  int floatingWrong = 0;
  for (int i = 0; i < 32; ++i)
  {
    for (int j = 0; j < 32; ++j)
    {
      const Vector2d p(0.5 + i * ulp, 0.5 + j * ulp);
      EXPECT_EQ(isCounterClockwise(p, q, r), j > i) << i << " " << j;
      EXPECT_EQ(isCounterClockwise(p, r, q), j < i) << i << " " << j;
      const double floating = densecorr::cross(q - p, r - p);
      floatingWrong += (floating > 0.0) != (j > i) ? 1 : 0;
    }
  }
  // The test only means something where rounding misleads.
  EXPECT_GT(floatingWrong, 0);
}

TEST(Geometry, ATinyTriangleKeepsItsOrientationWhereItsAreaUnderflows)
{
  const densecorr::Points2 uv = corners({0, 0}, {1e-200, 0}, {0, 1e-200});
  const densecorr::Triangles F = oneTriangle();
  EXPECT_EQ(densecorr::signedArea(F, uv, 0), 0.0);
  EXPECT_FALSE(densecorr::isFlipped(F, uv, 0));
}

TEST(Geometry, FlippedMeansNotStrictlyCounterClockwise)
{
  densecorr::Points2 uv(6, 2);
  uv << 0, 0, 1, 0, 0, 1, 1, 1, 2, 2, 3, 3;
  densecorr::Triangles F(4, 3);
  F << 0, 1, 2, // counter-clockwise
    0, 2, 1,    // clockwise
    3, 4, 5,    // collinear
    1, 3, 2;    // counter-clockwise
  EXPECT_FALSE(densecorr::isFlipped(F, uv, 0));
  EXPECT_TRUE(densecorr::isFlipped(F, uv, 1));
  EXPECT_TRUE(densecorr::isFlipped(F, uv, 2));
  EXPECT_FALSE(densecorr::isFlipped(F, uv, 3));
  EXPECT_EQ(densecorr::countFlipped(F, uv), 2);
  EXPECT_EQ(densecorr::countFlipped(densecorr::Triangles(0, 3), uv), 0);
}

TEST(Geometry, APolygonIsSimpleUnlessTwoOfItsEdgesMeetOutsideTheirCommonCorner)
{
  densecorr::Points2 lShape(6, 2);
  lShape << 0, 0, 2, 0, 2, 1, 1, 1, 1, 2, 0, 2;
  EXPECT_TRUE(densecorr::isSimplePolygon(lShape));
  // The same corners visited as a bow tie.
  densecorr::Points2 bowTie(4, 2);
  bowTie << 0, 0, 1, 1, 1, 0, 0, 1;
  EXPECT_FALSE(densecorr::isSimplePolygon(bowTie));
  // A strip bent round past a full turn laps over itself without any
  // crossing near a corner: the outer arc runs over its own start.
  const int steps = 40;
  densecorr::Points2 lapping(2 * steps, 2);
  for (int i = 0; i < steps; ++i)
  {
    const double angle = 2.4 * densecorr::pi * i / (steps - 1);
    lapping.row(i) << 2.0 * std::cos(angle), 2.0 * std::sin(angle);
    lapping.row(2 * steps - 1 - i) << std::cos(angle), std::sin(angle);
  }
  EXPECT_FALSE(densecorr::isSimplePolygon(lapping));
  // A touch counts: a corner on another edge.
  densecorr::Points2 touching(5, 2);
  touching << 0, 0, 2, 0, 1, 1, 2, 2, 1, 0;
  EXPECT_FALSE(densecorr::isSimplePolygon(touching));
}
