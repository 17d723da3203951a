// SPDX-License-Identifier: GPL-3.0-or-later
#include "Output.h"

#include "CommandLine.h"

#include "densecorr/FileWriting.h"
#include "densecorr/Mesh.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <system_error>
#include <thread>
#include <unistd.h>

namespace densecorr::app
{

namespace fs = std::filesystem;

namespace
{
/// Temporaries are `.NAME.densecorr-<tag>-<pid>-<random>` beside NAME: the
/// process id tells a later run whether their writer is still alive.
const std::string temporaryInfix = ".densecorr-";
/// The list a staged directory carries of what densecorr wrote into it.
const char* const manifestName = ".densecorr";

/// The staged outputs of this process, for the signal handler to remove.
/// Held while a staging directory is made, so that none appears after the
/// handler has removed them.
std::mutex stagedMutex;
std::set<fs::path>& stagedPaths()
{
  static std::set<fs::path> paths;
  return paths;
}

fs::path temporaryBeside(const fs::path& destination, const std::string& tag)
{
  std::random_device random;
  return destination.parent_path() /
    ("." + destination.filename().string() + temporaryInfix + tag + "-" +
      std::to_string(::getpid()) + "-" + std::to_string(random()));
}

/// The process id in a temporary's name, or 0 when it is not one of ours.
pid_t writerOf(const std::string& name, const std::string& prefix)
{
  if (name.compare(0, prefix.size(), prefix) != 0)
  {
    return 0;
  }
  const std::size_t dash = name.find('-', prefix.size());
  if (dash == std::string::npos)
  {
    return 0;
  }
  const std::string digits = name.substr(dash + 1, name.find('-', dash + 1) - dash - 1);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
    digits.size() > 9)
  {
    return 0;
  }
  return static_cast<pid_t>(std::stol(digits));
}

/// Removes the temporaries for `destination` left by runs that were killed
/// (their process is gone); those of runs still going are left alone.
void removeStaleTemporaries(const fs::path& destination)
{
  const std::string prefix = "." + destination.filename().string() + temporaryInfix;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(destination.parent_path(), error))
  {
    const pid_t writer = writerOf(entry.path().filename().string(), prefix);
    if (writer > 0 && writer != ::getpid() && ::kill(writer, 0) != 0 && errno == ESRCH)
    {
      std::error_code ignored;
      fs::remove_all(entry.path(), ignored);
    }
  }
}

/// The absolute destination, without "." or ".." steps or a trailing slash,
/// so that `--output .` and `--output DIR/` name the directory itself.
fs::path normalized(const fs::path& destination)
{
  if (destination.empty())
  {
    throw UsageError{"an output path is empty"};
  }
  fs::path path = fs::absolute(destination).lexically_normal();
  if (!path.has_filename() && path.has_parent_path() && path != path.root_path())
  {
    path = path.parent_path();
  }
  if (path == path.root_path())
  {
    throw Error(destination.string() + ": the root directory cannot be an output");
  }
  return path;
}

void requireWritableParent(const fs::path& destination, const std::string& shown)
{
  const fs::path parent = destination.parent_path();
  if (!fs::is_directory(parent))
  {
    throw Error(shown + ": the directory " + parent.string() + " does not exist");
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
  {
    throw Error(shown + ": cannot write in the directory " + parent.string() + " (" +
      std::strerror(errno) + ")");
  }
}

/// The entries a previous densecorr output lists in its manifest; empty when
/// it has none (it was not written by densecorr).
std::set<std::string> manifestEntries(const fs::path& directory)
{
  std::ifstream in(directory / manifestName, std::ios::binary);
  std::set<std::string> entries;
  try
  {
    const auto manifest = nlohmann::json::parse(in);
    if (manifest.value("format", "") == "densecorr-output")
    {
      for (const auto& entry : manifest.at("entries"))
      {
        entries.insert(entry.get<std::string>());
      }
    }
  }
  catch (const nlohmann::json::exception&)
  {
    entries.clear();
  }
  return entries;
}

/// Refuses to replace a directory holding anything densecorr did not write.
void requireReplaceable(const fs::path& directory, const std::string& shown)
{
  const std::set<std::string> ours = manifestEntries(directory);
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error))
  {
    const std::string name = entry.path().filename().string();
    if (name != manifestName && !ours.count(name))
    {
      throw Error(shown + ": exists and holds '" + name +
        "', which densecorr did not write there; nothing was done. Give a new or empty directory "
        "as the output, or a previous output of densecorr (which is replaced whole)");
    }
  }
  if (error)
  {
    throw Error(shown + ": cannot be read (" + error.message() + ")");
  }
}

/// Lists what the staged directory holds, so that a later run may replace it.
void writeManifest(const fs::path& staging, const std::string& shown)
{
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& entry : fs::directory_iterator(staging))
  {
    if (entry.path().filename() != manifestName)
    {
      entries.push_back(entry.path().filename().string());
    }
  }
  const nlohmann::json manifest = {{"format", "densecorr-output"}, {"version", 1},
    {"note", "written by densecorr; a later run may replace this directory whole"},
    {"entries", entries}};
  writeWholeFile((staging / manifestName).string(), manifest.dump(2) + "\n", shown);
}
} // namespace

StagedOutput::StagedOutput(const fs::path& destination, Kind kind)
  : destination_(normalized(destination))
  , kind_(kind)
{
  const std::string shown = destination.string();
  requireWritableParent(destination_, shown);
  if (kind_ == Kind::Directory && fs::exists(destination_))
  {
    if (!fs::is_directory(destination_))
    {
      throw Error(shown + ": exists and is not a directory");
    }
    requireReplaceable(destination_, shown);
  }
  if (kind_ == Kind::File && fs::is_directory(destination_))
  {
    throw Error(shown + ": is a directory, expected a file name");
  }
  removeStaleTemporaries(destination_);
  staging_ = temporaryBeside(destination_, "partial");
  // Keep the destination's extension so that writers that look at it behave.
  staging_ += destination_.extension();
  const std::lock_guard<std::mutex> lock(stagedMutex);
  std::error_code error;
  if (kind_ == Kind::Directory && !fs::create_directory(staging_, error))
  {
    throw Error(shown + ": cannot write in the directory " + destination_.parent_path().string() +
      " (" + error.message() + ")");
  }
  stagedPaths().insert(staging_);
}

StagedOutput::~StagedOutput()
{
  const std::lock_guard<std::mutex> lock(stagedMutex);
  if (!committed_)
  {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
  stagedPaths().erase(staging_);
}

std::string StagedOutput::shownName(const std::string& name) const
{
  return (name.empty() ? destination_ : destination_ / name).string();
}

void StagedOutput::writeText(const std::string& name, const std::string& text) const
{
  writeWholeFile((name.empty() ? staging_ : file(name)).string(), text, shownName(name));
}

void StagedOutput::commit()
{
  const std::string shown = destination_.string();
  std::error_code error;
  if (kind_ == Kind::Directory)
  {
    writeManifest(staging_, shown);
  }
  // A signal waits for the renames: between them the old output is aside.
  const std::lock_guard<std::mutex> lock(stagedMutex);
  if (kind_ == Kind::Directory && fs::exists(destination_) && !fs::is_empty(destination_))
  {
    // Looked at again: the user may have put something there meanwhile.
    requireReplaceable(destination_, shown);
    // rename() cannot replace a non-empty directory: move the old one aside first.
    const fs::path old = temporaryBeside(destination_, "old");
    fs::rename(destination_, old, error);
    if (!error)
    {
      fs::rename(staging_, destination_, error);
    }
    if (error)
    {
      throw Error(shown + ": could not be replaced (" + error.message() + ")");
    }
    fs::remove_all(old, error);
  }
  else
  {
    fs::rename(staging_, destination_, error);
    if (error)
    {
      throw Error(shown + ": could not be written (" + error.message() + ")");
    }
  }
  committed_ = true;
}

void requireDistinctFiles(const std::vector<std::pair<std::string, std::string>>& inputs,
  const std::vector<std::pair<std::string, std::string>>& outputs)
{
  // A path that cannot be resolved (a directory it cannot read) is compared
  // as it is spelled, never as an empty path equal to every other.
  const auto resolved = [](const std::string& path)
  {
    std::error_code error;
    const fs::path canonical = fs::weakly_canonical(fs::absolute(path), error);
    return error ? fs::absolute(path).lexically_normal() : canonical;
  };
  const auto same = [&](const std::string& a, const std::string& b)
  {
    std::error_code error;
    return fs::equivalent(a, b, error) || resolved(a) == resolved(b);
  };
  for (std::size_t o = 0; o < outputs.size(); ++o)
  {
    for (const auto& input : inputs)
    {
      if (same(outputs[o].second, input.second))
      {
        throw UsageError{outputs[o].first + " '" + outputs[o].second + "' is also " + input.first +
          ": an output must not overwrite an input"};
      }
    }
    for (std::size_t p = 0; p < o; ++p)
    {
      if (same(outputs[o].second, outputs[p].second))
      {
        throw UsageError{outputs[o].first + " and " + outputs[p].first + " name the same file '" +
          outputs[o].second + "'"};
      }
    }
  }
}

namespace
{
/// The write end of the pipe through which a signal handler wakes the
/// thread that cleans up (the one thing a handler may safely do).
int signalPipe = -1;

extern "C" void onSignal(int received)
{
  const unsigned char number = static_cast<unsigned char>(received);
  [[maybe_unused]] const ssize_t ignored = ::write(signalPipe, &number, 1);
}

[[noreturn]] void removeStagedOutputsAndExit(int readEnd)
{
  unsigned char received = 0;
  while (::read(readEnd, &received, 1) != 1)
  {
  }
  // Held to the end: no new staging directory appears after this.
  stagedMutex.lock();
  for (const fs::path& path : stagedPaths())
  {
    for (int attempt = 0; attempt < 3; ++attempt)
    {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  }
  std::fprintf(stderr, "\ndensecorr: %s: stopped, nothing written\n",
    received == SIGINT ? "interrupted" : "terminated");
  std::_Exit(128 + received);
}
} // namespace

void removeStagedOutputsOnSignals()
{
  int ends[2];
  if (::pipe(ends) != 0)
  {
    throw Error(std::string("cannot set up signal handling: ") + std::strerror(errno));
  }
  signalPipe = ends[1];
  // A handler, not a blocked mask and sigwait(): libraries start threads of
  // their own before main() (OpenBLAS's pool), and any thread may take the
  // signal.
  struct sigaction action = {};
  action.sa_handler = &onSignal;
  sigemptyset(&action.sa_mask);
  for (const int s : {SIGINT, SIGTERM, SIGHUP})
  {
    ::sigaction(s, &action, nullptr);
  }
  std::thread(&removeStagedOutputsAndExit, ends[0]).detach();
}

std::string csvField(const std::string& text)
{
  if (text.find_first_of(",\"\r\n") == std::string::npos)
  {
    return text;
  }
  std::string quoted = "\"";
  for (const char c : text)
  {
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return quoted + "\"";
}

} // namespace densecorr::app
