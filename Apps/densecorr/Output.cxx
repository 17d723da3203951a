// SPDX-License-Identifier: GPL-3.0-or-later
#include "Output.h"

#include "densecorr/Mesh.h"

#include <random>
#include <system_error>

namespace densecorr::app
{

namespace fs = std::filesystem;

namespace
{
fs::path besideWithSuffix(const fs::path& destination, const std::string& tag)
{
  std::random_device random;
  const fs::path parent = destination.has_parent_path() ? destination.parent_path() : fs::path(".");
  return parent /
    ("." + destination.filename().string() + "." + tag + "-" + std::to_string(random()));
}
} // namespace

StagedOutput::StagedOutput(fs::path destination, Kind kind)
  : destination_(std::move(destination))
  , kind_(kind)
{
  const fs::path parent =
    destination_.has_parent_path() ? destination_.parent_path() : fs::path(".");
  if (!fs::is_directory(parent))
  {
    throw Error(destination_.string() + ": the directory " + parent.string() + " does not exist");
  }
  if (kind_ == Kind::Directory && fs::exists(destination_) && !fs::is_directory(destination_))
  {
    throw Error(destination_.string() + ": exists and is not a directory");
  }
  if (kind_ == Kind::File && fs::is_directory(destination_))
  {
    throw Error(destination_.string() + ": is a directory, expected a file name");
  }
  staging_ = besideWithSuffix(destination_, "partial");
  if (kind_ == Kind::Directory)
  {
    fs::create_directory(staging_);
  }
  else
  {
    // Keep the destination's extension so that writers that look at it behave.
    staging_ += destination_.extension();
  }
}

StagedOutput::~StagedOutput()
{
  if (!committed_)
  {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

void StagedOutput::commit()
{
  std::error_code error;
  if (kind_ == Kind::Directory && fs::exists(destination_))
  {
    // rename() cannot replace a non-empty directory: move the old one aside first.
    const fs::path old = besideWithSuffix(destination_, "old");
    fs::rename(destination_, old, error);
    if (!error)
    {
      fs::rename(staging_, destination_, error);
    }
    if (error)
    {
      throw Error(destination_.string() + ": could not be replaced: " + error.message());
    }
    fs::remove_all(old, error);
  }
  else
  {
    fs::rename(staging_, destination_, error);
    if (error)
    {
      throw Error(destination_.string() + ": could not be written: " + error.message());
    }
  }
  committed_ = true;
}

} // namespace densecorr::app
