// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_GatheredPart_h
#define densecorr_GatheredPart_h

#include "densecorr/BoundaryTransfer.h"
#include "densecorr/SegmentedMesh.h"

namespace densecorr
{

/// One part's points, gathered from its mesh, for a densecorr::FlatPart.
struct GatheredPart
{
  GatheredPart(const SegmentedMesh& mesh, const PartIndex& part)
    : positions(part.gather(mesh.position))
    , uv(part.gather(mesh.planar))
    , landmark(part.gather(mesh.landmarkOfPoint))
    , triangles(part.triangles)
  {
  }
  FlatPart view() const { return {positions, uv, triangles, landmark}; }

  const Points positions;
  const Points2 uv;
  const Indices landmark;
  const Triangles& triangles;
};

} // namespace densecorr

#endif
