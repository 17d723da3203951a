// SPDX-License-Identifier: GPL-3.0-or-later
// Outputs that appear whole or not at all: everything is written to a
// temporary file or directory beside the destination and renamed into place
// only when the command has succeeded. Nothing of the user's is ever lost:
// an existing directory is replaced only when it is empty or a previous
// densecorr output (its `.densecorr` list names everything in it), and the
// temporaries of a run that was killed are removed by the next run.
#ifndef densecorr_app_Output_h
#define densecorr_app_Output_h

#include <filesystem>
#include <string>
#include <vector>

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
  /// Stages `destination` (a file or a directory), checking before any work
  /// that it can be written and would replace nothing of the user's.
  StagedOutput(const std::filesystem::path& destination, Kind kind);
  /// Removes what was staged unless commit() was called.
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  /// Where the output goes, as an absolute path.
  const std::filesystem::path& destination() const { return destination_; }
  /// Where to write: the temporary file, or the temporary directory.
  const std::filesystem::path& staging() const { return staging_; }
  /// A file inside the staged directory.
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  /// How messages name file(name) (or the staged file when name is empty):
  /// by where it is going, not by the temporary.
  std::string shownName(const std::string& name = "") const;
  /// Writes `text` to file(name) (or to the staged file when name is empty),
  /// every step checked: a full disk is an error naming the destination.
  void writeText(const std::string& name, const std::string& text) const;
  /// Moves the staged output into place, replacing an older one.
  void commit();

private:
  std::filesystem::path destination_;
  std::filesystem::path staging_;
  Kind kind_;
  bool committed_ = false;
};

/// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& text);

/// Throws UsageError when two of `files` (option name, path) are the same
/// file, or an output would overwrite an input: e.g. `--output` naming the
/// landmark file. Paths that do not exist yet compare by their spelling.
void requireDistinctFiles(const std::vector<std::pair<std::string, std::string>>& inputs,
  const std::vector<std::pair<std::string, std::string>>& outputs);

/// For the rest of the process, SIGINT, SIGTERM and SIGHUP remove every
/// staged output at once and end the process with 128 + the signal's number
/// (130 for Ctrl-C), whatever the threads are doing.
void removeStagedOutputsOnSignals();

} // namespace densecorr::app

#endif
