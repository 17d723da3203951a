// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/ErrorStatistics.h"

#include <algorithm>
#include <cmath>

namespace densecorr
{

double ErrorStatistics::fractionWithin(double threshold) const
{
  if (count == 0)
  {
    return 0.0;
  }
  const auto* end = sorted.data() + sorted.size();
  return static_cast<double>(std::upper_bound(sorted.data(), end, threshold) - sorted.data()) /
    count;
}

ErrorStatistics summarizeErrors(const Eigen::VectorXd& errors)
{
  ErrorStatistics s;
  s.count = static_cast<int>(errors.size());
  if (s.count == 0)
  {
    return s;
  }
  s.sorted = errors;
  std::sort(s.sorted.data(), s.sorted.data() + s.count);
  s.mean = s.sorted.mean();
  s.median =
    s.count % 2 ? s.sorted[s.count / 2] : 0.5 * (s.sorted[s.count / 2 - 1] + s.sorted[s.count / 2]);
  const int rank = static_cast<int>(std::ceil(0.9 * s.count));
  s.p90 = s.sorted[std::max(rank, 1) - 1];
  s.max = s.sorted[s.count - 1];
  return s;
}

} // namespace densecorr
