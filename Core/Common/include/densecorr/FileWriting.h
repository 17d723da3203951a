// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_FileWriting_h
#define densecorr_FileWriting_h

#include <string>

namespace densecorr
{

/// Writes `bytes` as the whole of file `fileName` (created or truncated),
/// checking every step, the close and the flush to the disk included: a full
/// disk or a lost permission is a densecorr::Error naming `shownName` (the
/// name the user knows, when fileName is a temporary) and the system's
/// reason, never a silently short file.
void writeWholeFile(
  const std::string& fileName, const std::string& bytes, const std::string& shownName);

/// Writes `bytes` as file `fileName` all at once: to a temporary beside it,
/// renamed into place only when whole, so that a failure leaves what was
/// at fileName (or nothing) as it was. Errors as writeWholeFile()'s.
void replaceWholeFile(const std::string& fileName, const std::string& bytes);

} // namespace densecorr

#endif
