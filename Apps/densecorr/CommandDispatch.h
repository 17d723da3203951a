// SPDX-License-Identifier: GPL-3.0-or-later
// `densecorr <command> [arguments]`: the command found by name and run, its
// failures turned into messages and exit statuses. The program's main() and
// the library entry that Python calls (LibraryEntry.cxx) both run it.
#ifndef densecorr_app_CommandDispatch_h
#define densecorr_app_CommandDispatch_h

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace densecorr::app
{

/// Runs the command line `args` (the command's name first, as after the
/// program's name) and returns its exit status: 0, 1 when the command
/// failed, 2 for a bad command line. `prepare` is called once a command is
/// about to run (not for help); the message of a failure goes to `errors`.
int runCommand(
  const std::vector<std::string>& args, const std::function<void()>& prepare, std::ostream& errors);

} // namespace densecorr::app

#endif
