// SPDX-License-Identifier: GPL-3.0-or-later
// A scratch file for the harnesses that must hand a path to the code under
// test: in $TMPDIR if set, else /dev/shm (memory, no disk wear), else /tmp;
// unique per process, removed when the object goes.
#ifndef densecorr_FuzzTempFile_h
#define densecorr_FuzzTempFile_h

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace densecorr::fuzz
{

inline std::string scratchDirectory()
{
  if (const char* tmp = std::getenv("TMPDIR"); tmp && *tmp)
  {
    return tmp;
  }
  return access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
}

class TempFile
{
public:
  /// A path ending in `suffix` (e.g. ".landmarks.json"), not yet created.
  explicit TempFile(const std::string& suffix)
    : path_(scratchDirectory() + "/densecorr-fuzz-" + std::to_string(getpid()) + suffix)
  {
  }
  /// The same, holding `size` bytes of `data`.
  TempFile(const std::string& suffix, const void* data, std::size_t size)
    : TempFile(suffix)
  {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out)
    {
      std::fprintf(stderr, "cannot write the scratch file %s\n", path_.c_str());
      std::abort();
    }
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return path_; }

private:
  std::string path_;
};

} // namespace densecorr::fuzz

#endif
