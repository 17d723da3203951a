// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_MapTransfer_h
#define densecorr_MapTransfer_h

#include "densecorr/MeshMap.h"

namespace densecorr
{

/// How a carried point value comes from the corners of the triangle that
/// holds a point's image.
enum class TransferRule
{
  /// Weighted by the image's barycentric weights: scalars, vectors.
  Interpolate,
  /// The value of the corner with the largest weight: labels, which must
  /// never be blended into values no point had.
  NearestCorner
};

/// Carries values from the points of mesh A to the points of mesh B. `values`
/// has one row per point of A (any number of columns); `fromTriangles` are
/// A's triangles; `map` is B's map onto A (its points' images on A, as
/// target_to_source.vtp holds them for B the target). Rows of points
/// without an image are NaN. Throws densecorr::Error when the map names a
/// triangle A does not have.
Eigen::MatrixXd transferPointValues(const Triangles& fromTriangles, const Eigen::MatrixXd& values,
  const MeshMap& map, TransferRule rule);

/// Carries values from the triangles of mesh A (`from`, one row of `values`
/// per triangle) to the triangles of mesh B (`toTriangles`, `map` B's map onto
/// A): each triangle of B takes the value of the triangle of A closest to
/// the image of its centroid (the mean of its corners' images), never a
/// blend. Rows of triangles with a corner without an image are NaN.
Eigen::MatrixXd transferCellValues(const TriangleMesh& from, const Eigen::MatrixXd& values,
  const Triangles& toTriangles, const MeshMap& map);

/// The points of a mesh moved towards their images by `blend` in [0, 1]:
/// (1 - blend) x + blend image, so 0 is the mesh itself and 1 the mesh at
/// the other's shape (its connectivity kept: the registered template of
/// template-based workflows). Points without an image stay where they are.
Points morphPoints(const Points& points, const MeshMap& map, double blend);

} // namespace densecorr

#endif
