// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_Geometry_h
#define densecorr_Geometry_h

#include "densecorr/Mesh.h"

#include <Eigen/Core>

namespace densecorr
{

inline constexpr double pi = 3.14159265358979323846;

/// The z component of the cross product of two plane vectors (row or
/// column): twice the signed area they span, positive when b lies
/// counter-clockwise of a. A template so that Eigen expressions such as
/// `b - a` are used as they are, without a temporary per call.
template <typename A, typename B>
double cross(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/// The area of triangle f of F on the 3-D surface V.
double triangleArea(const Points& V, const Triangles& F, int f);

/// The total area of the triangles F on the 3-D surface V.
double surfaceArea(const Points& V, const Triangles& F);

/// The Jacobian of the affine map from planar triangle f of F at uv onto
/// its 3-D triangle on V (a planar step d goes to the 3-D step J d); zero
/// where the planar triangle has no area.
Eigen::Matrix<double, 3, 2> surfaceJacobian(
  const Points& V, const Points2& uv, const Triangles& F, int f);

/// The signed area of planar triangle f of F at positions uv: positive when
/// its corners run counter-clockwise in uv. Floating point: for a size or a
/// weight; whether a triangle is flipped is decided by isFlipped(), exactly.
double signedArea(const Triangles& F, const Points2& uv, int f);

/// The sum of the signed areas of the planar triangles F at uv: for a map of
/// a disk, the area its boundary encloses, whatever folds inside.
double totalSignedArea(const Triangles& F, const Points2& uv);

/// Whether a, b, c run strictly counter-clockwise, decided exactly (CGAL's
/// filtered exact orientation): the answer is that of the real numbers the
/// doubles stand for, so collinear corners are never counter-clockwise, and
/// a nearly collinear triangle gets its true sign whatever its size.
bool isCounterClockwise(
  const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

/// The one definition of a fold in a planar map: triangle f of F is flipped
/// at uv unless its corners run strictly counter-clockwise, exactly (see
/// isCounterClockwise). No tolerance: a degenerate triangle (zero area,
/// collinear or repeated corners) counts as flipped, because a map through
/// it is not locally injective; a sliver of tiny positive area does not.
/// Measures that need a tolerance band (Distortion's degenerateCount) keep it
/// beside this count, never inside it.
bool isFlipped(const Triangles& F, const Points2& uv, int f);

/// The number of triangles of F that isFlipped() at uv.
int countFlipped(const Triangles& F, const Points2& uv);

/// Whether the closed polygon through the rows of `corners`, in order, is
/// simple: no two of its edges meet but consecutive ones at their common
/// corner, decided exactly. A map of a disk with that boundary and no fold is
/// then one-to-one; with a boundary that is not simple, a map can be free of
/// folds and still lay the part over itself.
bool isSimplePolygon(const Points2& corners);

} // namespace densecorr

#endif
