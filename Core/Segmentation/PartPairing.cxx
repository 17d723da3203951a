// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/PartPairing.h"

#include "densecorr/Mesh.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace densecorr
{

namespace
{
using LandmarkSet = std::vector<int>;

std::string describe(const LandmarkSet& landmarks, const std::vector<std::string>& names)
{
  std::ostringstream text;
  text << "{";
  for (std::size_t i = 0; i < landmarks.size(); ++i)
  {
    text << (i ? ", " : "") << names.at(landmarks[i]);
  }
  text << "}";
  return text.str();
}

std::map<LandmarkSet, int> indexBySet(
  const std::vector<LandmarkSet>& parts, const char* side, const std::vector<std::string>& names)
{
  std::map<LandmarkSet, int> index;
  for (int p = 0; p < static_cast<int>(parts.size()); ++p)
  {
    LandmarkSet key = parts[p];
    std::sort(key.begin(), key.end());
    const auto [it, inserted] = index.emplace(key, p);
    if (!inserted)
    {
      std::ostringstream message;
      message << "the " << side << " parts " << it->second << " and " << p
              << " contain the same landmarks " << describe(key, names)
              << ", so they cannot be paired: add an interior landmark to one of them";
      throw Error(message.str());
    }
  }
  return index;
}
} // namespace

PartPairing pairParts(const std::vector<LandmarkSet>& sourcePartLandmarks,
  const std::vector<LandmarkSet>& targetPartLandmarks, const std::vector<std::string>& names)
{
  const auto sourceIndex = indexBySet(sourcePartLandmarks, "source", names);
  const auto targetIndex = indexBySet(targetPartLandmarks, "target", names);
  PartPairing pairing;
  pairing.targetOfSource.assign(sourcePartLandmarks.size(), -1);
  pairing.sourceOfTarget.assign(targetPartLandmarks.size(), -1);
  for (const auto& [landmarks, source] : sourceIndex)
  {
    const auto match = targetIndex.find(landmarks);
    if (match == targetIndex.end())
    {
      std::ostringstream message;
      message << "source part " << source << " with landmarks " << describe(landmarks, names)
              << " has no target part with the same landmarks (the target parts contain";
      for (const auto& other : targetIndex)
      {
        message << " " << describe(other.first, names);
      }
      message << "): the paths cut the two meshes differently";
      throw Error(message.str());
    }
    pairing.targetOfSource[source] = match->second;
    pairing.sourceOfTarget[match->second] = source;
  }
  for (const auto& [landmarks, target] : targetIndex)
  {
    if (pairing.sourceOfTarget[target] < 0)
    {
      throw Error("target part " + std::to_string(target) + " with landmarks " +
        describe(landmarks, names) + " has no source part with the same landmarks");
    }
  }
  return pairing;
}

} // namespace densecorr
