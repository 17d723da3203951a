// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_MeshMap_h
#define densecorr_MeshMap_h

#include "densecorr/Mesh.h"

namespace densecorr
{

/// One side's dense map onto the other mesh, as FORMATS.md's
/// source_to_target.vtp (or target_to_source.vtp) holds it: what stage 5
/// writes and everything after it (evaluation, transfer, morph) reads.
struct MeshMap
{
  /// #V triangle of the other mesh holding each point's image (-1: no image).
  Indices triangle;
  /// #V by 3 weights of that triangle's corners, in cell order.
  Points barycentric;
  /// #V by 3 images on the other surface.
  Points point;
};

} // namespace densecorr

#endif
