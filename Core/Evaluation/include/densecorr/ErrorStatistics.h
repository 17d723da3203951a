// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_ErrorStatistics_h
#define densecorr_ErrorStatistics_h

#include <Eigen/Core>

#include <vector>

namespace densecorr
{

/// Summary of a set of non-negative errors.
struct ErrorStatistics
{
  int count = 0;
  double mean = 0.0;
  double median = 0.0;
  /// Nearest-rank 90th percentile: the smallest error with at least 90% of
  /// the errors at or below it.
  double p90 = 0.0;
  double max = 0.0;
  /// The errors in increasing order (the sorted error curve).
  Eigen::VectorXd sorted;

  /// Fraction of the errors at or below `threshold` (the cumulative curve).
  double fractionWithin(double threshold) const;
};

/// Statistics of `errors`; all zero for an empty set.
ErrorStatistics summarizeErrors(const Eigen::VectorXd& errors);

} // namespace densecorr

#endif
