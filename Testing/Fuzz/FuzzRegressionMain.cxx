// SPDX-License-Identifier: GPL-3.0-or-later
// A main() for the libFuzzer harnesses of this directory when they are built
// without libFuzzer (the ordinary gcc build): runs LLVMFuzzerTestOneInput once
// on every file given, and on every regular file under every directory given,
// in sorted order. ctest runs each harness so over its seed corpus (tests
// Fuzz.<target>.corpus): the inputs found once stay checked in CI, while the
// open-ended search is Scripts/fuzz.sh's. A crash or an exception ends the
// program abnormally, which fails the test; the file being run is printed
// before it runs, so the output names the culprit.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv)
{
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i)
  {
    const fs::path argument = argv[i];
    if (fs::is_directory(argument))
    {
      std::vector<fs::path> files;
      for (const auto& entry : fs::recursive_directory_iterator(argument))
      {
        if (entry.is_regular_file())
        {
          files.push_back(entry.path());
        }
      }
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    }
    else if (fs::is_regular_file(argument))
    {
      inputs.push_back(argument);
    }
    else
    {
      std::fprintf(stderr, "%s: no such file or directory\n", argv[i]);
      return 2;
    }
  }
  if (inputs.empty())
  {
    std::fprintf(stderr, "usage: %s FILE_OR_DIRECTORY...: no input found\n", argv[0]);
    return 2;
  }
  for (const auto& path : inputs)
  {
    std::printf("Running: %s\n", path.c_str());
    std::fflush(stdout);
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof())
    {
      std::fprintf(stderr, "%s: cannot be read\n", path.c_str());
      return 2;
    }
    // A copy of exactly the input's size, so that ASan sees reads past its end.
    std::vector<uint8_t> data(bytes.begin(), bytes.end());
    // libFuzzer never passes a null pointer, not even for an empty input.
    static const uint8_t none = 0;
    LLVMFuzzerTestOneInput(data.empty() ? &none : data.data(), data.size());
  }
  std::printf("Executed %zu inputs without a finding\n", inputs.size());
  return 0;
}
