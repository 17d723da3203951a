// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_GroundTruth_h
#define densecorr_GroundTruth_h

#include "densecorr/ErrorStatistics.h"
#include "densecorr/Mesh.h"
#include "densecorr/SurfacePoint.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace densecorr
{

/// For each source vertex, its true location on the target (docs/FORMATS.md).
struct GroundTruth
{
  /// One location on the target per source vertex, in source point order;
  /// triangle -1 (and zero weights) where there is none.
  std::vector<SurfacePoint> truth;
};

/// Parses a ground-truth CSV (docs/FORMATS.md). Throws densecorr::Error
/// naming fileName and the line when the header, a row's fields, the row
/// count (sourceVertices), a triangle index (target.triangleCount()) or the
/// weights (each in [0, 1], summing to 1 within 1e-6) are wrong.
GroundTruth parseGroundTruth(const std::string& text, const std::string& fileName,
  int sourceVertices, const TriangleMesh& target);
/// The same, reading the file.
GroundTruth readGroundTruth(
  const std::string& fileName, int sourceVertices, const TriangleMesh& target);
/// Writes truth in the format parseGroundTruth() reads (weights round-trip).
void writeGroundTruth(
  const GroundTruth& truth, const TriangleMesh& target, const std::string& fileName);

struct GroundTruthOptions
{
  /// Source vertices measured at most; more vertices than this are sampled
  /// (reproducibly: the first sampleSize of a Fisher-Yates shuffle driven by
  /// std::mt19937 with `seed`, whose output the standard fixes). 0: all.
  int sampleSize = 1000;
  unsigned seed = 5489u;
};

/// Kim et al. 2011's error for a map against ground truth.
struct GroundTruthEvaluation
{
  /// Source vertices measured, increasing.
  std::vector<int> sample;
  /// Per sampled vertex: exact geodesic distance on the target between its
  /// mapped and its true point, over sqrt(target area).
  Eigen::VectorXd errors;
  ErrorStatistics statistics;
  double targetArea = 0.0;
};

/// Total area of the triangles: Kim et al.'s errors are over its square root.
double surfaceArea(const TriangleMesh& mesh);

/// The fractions within which the cumulative curve is reported.
constexpr double groundTruthThresholds[] = {0.025, 0.05, 0.10};

/// Measures `mapped` (the image of each source vertex on the target) against
/// `truth`. Source vertices without an image (triangle -1) count as unmapped
/// and make this throw densecorr::Error naming the first.
GroundTruthEvaluation evaluateGroundTruth(const TriangleMesh& target,
  const std::vector<SurfacePoint>& mapped, const GroundTruth& truth,
  const GroundTruthOptions& options = {});

} // namespace densecorr

#endif
