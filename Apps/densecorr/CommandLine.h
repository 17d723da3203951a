// SPDX-License-Identifier: GPL-3.0-or-later
// Argument parsing for the densecorr subcommands: positional arguments plus
// `--name value` options and `--flag` switches, with errors that name the
// argument at fault.
#ifndef densecorr_app_CommandLine_h
#define densecorr_app_CommandLine_h

#include <map>
#include <set>
#include <string>
#include <vector>

namespace densecorr::app
{

/// Thrown for a bad command line; main() prints it with the usage.
struct UsageError
{
  std::string message;
};

class CommandLine
{
public:
  /// Parses args; `options` take a value, `flags` do not.
  CommandLine(const std::vector<std::string>& args, const std::set<std::string>& options,
    const std::set<std::string>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  /// The value of --name; throws UsageError when it is missing.
  std::string required(const std::string& name) const;
  std::string value(const std::string& name, const std::string& fallback) const;
  /// The value of --name as an integer in [low, high].
  int integer(const std::string& name, int fallback, int low, int high) const;
  /// The value of --name as a finite number in [low, high].
  double real(const std::string& name, double fallback, double low, double high) const;
  /// A switch with a negation: true for --name, false for --no-name,
  /// `fallback` for neither (both are a UsageError). Both must be flags.
  bool toggle(const std::string& name, bool fallback) const;
  /// One of `choices`, or a UsageError listing them.
  std::string choice(const std::string& name, const std::vector<std::string>& choices,
    const std::string& fallback) const;

private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

} // namespace densecorr::app

#endif
