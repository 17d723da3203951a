// SPDX-License-Identifier: GPL-3.0-or-later
// Outputs that appear whole or not at all: everything is written to a
// temporary file or directory beside the destination and renamed into place
// only when the command has succeeded.
#ifndef densecorr_app_Output_h
#define densecorr_app_Output_h

#include <filesystem>

namespace densecorr::app
{

class StagedOutput
{
public:
  enum class Kind
  {
    File,
    Directory
  };
  /// Stages `destination` (a file or a directory). Fails early when its
  /// parent directory does not exist.
  StagedOutput(std::filesystem::path destination, Kind kind);
  /// Removes what was staged unless commit() was called.
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  /// Where to write: the temporary file, or the temporary directory.
  const std::filesystem::path& staging() const { return staging_; }
  /// A file inside the staged directory.
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  /// Moves the staged output into place, replacing an older one.
  void commit();

private:
  std::filesystem::path destination_;
  std::filesystem::path staging_;
  Kind kind_;
  bool committed_ = false;
};

} // namespace densecorr::app

#endif
