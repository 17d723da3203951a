// SPDX-License-Identifier: GPL-3.0-or-later
// distancesFrom's progress callback: a Cancelled it throws comes out at once
// and leaves the mesh as it was (the heat method's scratch map removed).
#include "SyntheticMeshes.h"
#include "densecorr/GeodesicDistance.h"

#include <gtest/gtest.h>

TEST(GeodesicDistanceCancel, ACancelStopsAtOnceAndTheNextQueryIsUnchanged)
{
  const auto mesh = densecorr::testing::torus(2.0, 0.7, 40, 20);
  const densecorr::SurfaceGeodesics geodesics(mesh);
  densecorr::SurfacePoint seed;
  seed.vertex = 0;
  seed.triangle = 0;
  seed.barycentric = Eigen::Vector3d(1.0, 0.0, 0.0);
  for (const auto method : {densecorr::DistanceMethod::Exact, densecorr::DistanceMethod::Heat})
  {
    int calls = 0;
    const auto plain = geodesics.distancesFrom(seed, method, [&](double) { ++calls; });
    ASSERT_GE(calls, 3);
    for (int cancelAt = 1; cancelAt <= calls; ++cancelAt)
    {
      int seen = 0;
      int after = 0;
      const auto cancelling = [&](double)
      {
        after += seen >= cancelAt;
        if (++seen >= cancelAt)
        {
          throw densecorr::Cancelled();
        }
      };
      EXPECT_THROW(geodesics.distancesFrom(seed, method, cancelling), densecorr::Cancelled);
      EXPECT_EQ(after, 0);
      const auto again = geodesics.distancesFrom(seed, method);
      EXPECT_EQ(again, plain) << "cancelled at call " << cancelAt;
    }
  }
}
