// SPDX-License-Identifier: GPL-3.0-or-later
// VTK's own messages, said the way densecorr says its own: once, without
// the source file, line and object address VTK puts before them, and
// without the executive's dump of a failed request (the command reports
// the failure itself, from the filter's error).
#ifndef densecorr_app_Messages_h
#define densecorr_app_Messages_h

#include <string>

namespace densecorr::app
{

/// The message of a VTK error or warning text, without VTK's prefix
/// ("Warning: In FILE, line N\nvtkClass (0x...): ") and trailing newlines.
std::string vtkMessageText(const std::string& text);

/// Makes VTK print its warnings as "densecorr: warning: ..." and keep its
/// errors for lastVTKError() instead of printing them.
void routeVTKMessages();

/// The last error VTK reported and no command turned into its own message.
std::string lastVTKError();

} // namespace densecorr::app

#endif
