// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/FileWriting.h"

#include "densecorr/Mesh.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace densecorr
{

namespace
{
[[noreturn]] void failWriting(const std::string& shownName, int error)
{
  throw Error(shownName + ": could not be written (" + std::strerror(error) + ")");
}
} // namespace

void writeWholeFile(
  const std::string& fileName, const std::string& bytes, const std::string& shownName)
{
  const int file = ::open(fileName.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (file < 0)
  {
    failWriting(shownName, errno);
  }
  std::size_t written = 0;
  while (written < bytes.size())
  {
    const ssize_t now = ::write(file, bytes.data() + written, bytes.size() - written);
    if (now < 0 && errno == EINTR)
    {
      continue;
    }
    if (now <= 0)
    {
      const int error = now < 0 ? errno : ENOSPC;
      ::close(file);
      failWriting(shownName, error);
    }
    written += static_cast<std::size_t>(now);
  }
  // A file system may accept the bytes and only find no room for them when
  // they are flushed; only then is the file known to be whole.
  if (::fsync(file) != 0 && errno != EINVAL && errno != EROFS)
  {
    const int error = errno;
    ::close(file);
    failWriting(shownName, error);
  }
  if (::close(file) != 0)
  {
    failWriting(shownName, errno);
  }
}

void replaceWholeFile(const std::string& fileName, const std::string& bytes)
{
  const std::string temporary = fileName + ".partial-" + std::to_string(::getpid());
  try
  {
    writeWholeFile(temporary, bytes, fileName);
  }
  catch (const Error&)
  {
    std::remove(temporary.c_str());
    throw;
  }
  if (std::rename(temporary.c_str(), fileName.c_str()) != 0)
  {
    const int error = errno;
    std::remove(temporary.c_str());
    failWriting(fileName, error);
  }
}

} // namespace densecorr
