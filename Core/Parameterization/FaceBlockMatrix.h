// SPDX-License-Identifier: GPL-3.0-or-later
// Private to Core/Parameterization: the sparse matrices of ABF++ and of the
// angle reconstruction are both sums of per-triangle 6 by 6 blocks.
#ifndef densecorr_FaceBlockMatrix_h
#define densecorr_FaceBlockMatrix_h

#include "densecorr/Mesh.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <array>
#include <vector>

namespace densecorr::detail
{

/// The sparse Cholesky factorisation of both systems (lower triangles of
/// FaceBlockMatrix's matrices): CHOLMOD's supernodal one, which with
/// OpenBLAS factorises the ABF++ system of a 205k-triangle part about 4
/// times faster than Eigen's simplicial LLT and grows less with size
/// (measured with BenchmarkABF). Its fill-reducing ordering is found on the
/// graph of the 2 by 2 blocks (the vertices), which keeps each vertex's two
/// rows together. CHOLMOD ordering the scalar matrix (twice the nodes, four
/// times the edges) put 15% of a 1M-vertex map's CPU time into METIS, over
/// half as much as went into the BLAS of all factorisations and solves.
class SparseCholesky
{
public:
  SparseCholesky() = default;
  /// Analyses and factorises `lower` at once (see analyzePattern).
  explicit SparseCholesky(
    const Eigen::SparseMatrix<double>& lower, const std::vector<int>& blockOrder = {});
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// The ordering and symbolic factorisation, kept for every matrix of the
  /// same pattern that factorize() is given later. blockOrder: the blocks
  /// in the order to eliminate them (as unknownOrdering gives), or empty to
  /// find one for `lower` alone.
  void analyzePattern(
    const Eigen::SparseMatrix<double>& lower, const std::vector<int>& blockOrder = {});
  void factorize(const Eigen::SparseMatrix<double>& lower);
  Eigen::ComputationInfo info() const { return solver_.info(); }
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const;

private:
  /// Rows in the order factorised: P A P^T is what CHOLMOD sees.
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> permutation_;
  Eigen::SparseMatrix<double> permuted_;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver_;
};

/// A fill-reducing order of the vertices of the triangles F (vertex order[k]
/// eliminated k-th; empty if CHOLMOD fails). Every system of one part,
/// whichever of its vertices are unknowns, is factorised well in this order
/// restricted to its unknowns: nested dissection's separators stay
/// separators. One ordering serves ABF++ and the reconstruction: on a
/// 1M-triangle part METIS took 3 s, the factorisation 5 s.
std::vector<int> vertexOrdering(const Triangles& F, int vertexCount);

/// vertexOrder restricted to the unknowns, as block indices, empty when it is
/// empty (unknownOfVertex: each vertex's block index, or -1 for a vertex
/// that is not an unknown).
std::vector<int> unknownOrdering(
  const std::vector<int>& vertexOrder, const std::vector<int>& unknownOfVertex);

/// Lower triangle of a symmetric sparse matrix with two rows and columns per
/// unknown vertex (block c owns rows 2c and 2c + 1), summed from one 6 by 6
/// contribution per triangle (rows 2k, 2k + 1 belong to its corner k).
///
/// The pattern is built once; each assembly only adds values at precomputed
/// offsets, so a solver can keep its symbolic analysis across assemblies.
class FaceBlockMatrix
{
public:
  /// F: #F by 3; unknownOfVertex: #V, block index of each vertex or -1 for a
  /// vertex that is not an unknown; unknownCount: number of blocks.
  FaceBlockMatrix(const Triangles& F, const std::vector<int>& unknownOfVertex, int unknownCount);

  void setZero() { matrix_.coeffs().setZero(); }
  /// Adds face f's symmetric 6 by 6 contribution (read in full); rows and
  /// columns of corners that are not unknowns are ignored.
  void add(int f, const Eigen::Matrix<double, 6, 6>& contribution);
  /// The block index of corner k of face f, or -1.
  int unknown(int f, int k) const { return cornerUnknown_[3 * f + k]; }

  const Eigen::SparseMatrix<double>& matrix() const { return matrix_; }

private:
  Eigen::SparseMatrix<double> matrix_;
  std::vector<int> cornerUnknown_;
  /// Per face, for corner pairs (0,0) (1,1) (2,2) (0,1) (0,2) (1,2): where
  /// the pair's block starts in its first and in its second column.
  std::vector<std::array<int, 12>> offsets_;
};

} // namespace densecorr::detail

#endif
