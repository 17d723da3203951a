// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_PartPairing_h
#define densecorr_PartPairing_h

#include <string>
#include <vector>

namespace densecorr
{

/// Which target part each source part is paired with, and back.
struct PartPairing
{
  std::vector<int> targetOfSource;
  std::vector<int> sourceOfTarget;
};

/// Pairs the parts of source and target by the landmarks they contain (each
/// a set of landmark indices). Throws densecorr::Error when a part has no
/// partner, or when two parts of one side contain the same landmarks (then
/// an interior landmark in one of them tells them apart); `names` gives the
/// landmark names for the messages.
PartPairing pairParts(const std::vector<std::vector<int>>& sourcePartLandmarks,
  const std::vector<std::vector<int>>& targetPartLandmarks, const std::vector<std::string>& names);

} // namespace densecorr

#endif
