// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 11's figure: reading a landmark file is linear in its landmarks
// (100k landmarks took 27 s only to be rejected). Parses files of N
// landmarks with one closed path through all of them, and a file whose last
// landmark repeats a name, and prints the time per landmark for each N: a
// linear parser keeps it flat.
//
// usage: BenchmarkLandmarks [largest N (default 200000)]
#include "densecorr/Landmarks.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
std::string landmarkFile(int count, bool repeatLastName)
{
  std::string list, path;
  for (int i = 0; i < count; ++i)
  {
    const std::string name = "l" + std::to_string(repeatLastName && i == count - 1 ? 0 : i);
    list += std::string(i ? "," : "") + "{\"name\": \"" + name +
      "\", \"source\": {\"vertex\": " + std::to_string(i) +
      "}, \"target\": {\"vertex\": " + std::to_string(i) + "}}";
    path += std::string(i ? ",\"" : "\"") + name + "\"";
  }
  return "{\"format\": \"densecorr-landmarks\", \"version\": 1, \"landmarks\": [" + list +
    "], \"closed_paths\": [[" + path + "]]}";
}

double secondsToParse(const std::string& text)
{
  const auto start = std::chrono::steady_clock::now();
  try
  {
    densecorr::parseLandmarks(text, "benchmark.landmarks.json");
  }
  catch (const densecorr::Error&)
  {
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

int main(int argc, char* argv[])
{
  const int largest = argc > 1 ? std::atoi(argv[1]) : 200000;
  std::printf(
    "%10s %10s %12s %16s %16s\n", "landmarks", "MB", "valid s", "rejected s", "us/landmark");
  for (int count = 12500; count <= largest; count *= 2)
  {
    const std::string valid = landmarkFile(count, false);
    const double parse = secondsToParse(valid);
    const double reject = secondsToParse(landmarkFile(count, true));
    std::printf("%10d %10.1f %12.3f %16.3f %16.2f\n", count, valid.size() / 1e6, parse, reject,
      1e6 * parse / count);
  }
  return 0;
}
