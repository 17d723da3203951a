// SPDX-License-Identifier: GPL-3.0-or-later
#include "SegmentedSpheres.h"

#include "densecorr/Geometry.h"

#include <gtest/gtest.h>

namespace
{
using namespace densecorr;
namespace dt = densecorr::testing;

TEST(FlattenParts, EachPartIsFlattenedAsFlattenABFFlattensItAlone)
{
  const SegmentedMesh mesh = dt::segmentedSphere(Side::Source).mesh;
  const FlattenedParts flat = flattenParts(mesh.position, mesh.triangles, mesh.partOfTriangle);
  const auto parts = indexParts(mesh, "sphere");
  ASSERT_EQ(flat.parts.size(), parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const FlattenResult alone =
      flattenABF(parts[p].gather(mesh.position), parts[p].triangles, ABFOptions{});
    EXPECT_EQ(parts[p].gather(flat.uv), alone.uv) << "part " << p;
    EXPECT_TRUE(flat.parts[p].flat.converged);
    EXPECT_GE(flat.parts[p].distortion.stretchL2, 1.0 - 1e-12);
  }
  EXPECT_EQ(flat.flipped.sum(), countFlipped(mesh.triangles, flat.uv));
  EXPECT_EQ(flat.flipped.sum(), 0);
  EXPECT_TRUE(flat.warnings.empty());
}

TEST(FlattenParts, APartIdBeyondTheTrianglesIsNamed)
{
  SegmentedMesh mesh = dt::segmentedSphere(Side::Source).mesh;
  mesh.partOfTriangle[3] = static_cast<int>(mesh.partOfTriangle.size());
  try
  {
    flattenParts(mesh.position, mesh.triangles, mesh.partOfTriangle);
    FAIL() << "expected an error";
  }
  catch (const Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("triangle 3 has the part id"), std::string::npos)
      << error.what();
  }
}

} // namespace
