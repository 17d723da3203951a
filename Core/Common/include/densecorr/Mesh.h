// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_Mesh_h
#define densecorr_Mesh_h

#include <Eigen/Core>

#include <stdexcept>
#include <string>

/// The algorithms of densecorr. Matrices follow libigl's conventions: one row
/// per element, shapes given as `#V by 3`.
namespace densecorr
{

/// #V by 3 vertex positions.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3>;
/// #V by 2 planar positions (a flattening).
using Points2 = Eigen::Matrix<double, Eigen::Dynamic, 2>;
/// #F by 3 vertex indices of counter-clockwise triangles.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3>;
/// #V (or #F) integers, one per element.
using Indices = Eigen::VectorXi;

/// A triangle mesh: point i is row i of `points`.
struct TriangleMesh
{
  Points points;
  Triangles triangles;

  int vertexCount() const { return static_cast<int>(points.rows()); }
  int triangleCount() const { return static_cast<int>(triangles.rows()); }
};

/// Every error densecorr reports: the message names what is wrong and where
/// (file, landmark, path, part), ready to be shown to a user as it is.
class Error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Thrown through the algorithms when a progress callback asks them to stop
/// (a user cancelled): not a fault of the input. Everything the algorithm
/// held is released on the way out; callers report it as cancelled.
class Cancelled : public std::runtime_error
{
public:
  Cancelled()
    : std::runtime_error("cancelled")
  {
  }
};

} // namespace densecorr

#endif
