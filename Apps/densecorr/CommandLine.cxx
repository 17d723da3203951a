// SPDX-License-Identifier: GPL-3.0-or-later
#include "CommandLine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

namespace densecorr::app
{

namespace
{
/// Options of earlier versions and their one spelling now (issue 12).
const std::map<std::string, std::string> renamed = {{"geodesic", "--geodesic-method"},
  {"max-iterations", "--maximum-iterations"}, {"allow-non-disk", "--allow-non-disk-parts"},
  {"keep-holes", "--no-fill-holes"}};

std::string shown(double number)
{
  std::ostringstream text;
  text << number;
  return text.str();
}
} // namespace

CommandLine::CommandLine(const std::vector<std::string>& args, const std::set<std::string>& options,
  const std::set<std::string>& flags)
{
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0)
    {
      positional_.push_back(arg);
      continue;
    }
    const std::string name = arg.substr(2);
    if (!flags.count(name) && !options.count(name))
    {
      const auto now = renamed.find(name);
      if (now != renamed.end() &&
        (flags.count(now->second.substr(2)) || options.count(now->second.substr(2))))
      {
        throw UsageError{"unknown option " + arg + ": it is spelled " + now->second + " now"};
      }
      throw UsageError{"unknown option " + arg};
    }
    if (values_.count(name))
    {
      throw UsageError{"option " + arg + " is given twice"};
    }
    if (flags.count(name))
    {
      values_[name] = "1";
      continue;
    }
    if (i + 1 >= args.size())
    {
      throw UsageError{"option " + arg + " needs a value"};
    }
    const std::string& value = args[++i];
    if (value.compare(0, 2, "--") == 0)
    {
      // `--output --pictures` would otherwise make a directory named --pictures.
      throw UsageError{"option " + arg + " needs a value, not the option " + value};
    }
    values_[name] = value;
  }
}

std::string CommandLine::required(const std::string& name) const
{
  const auto it = values_.find(name);
  if (it == values_.end())
  {
    throw UsageError{"option --" + name + " is required"};
  }
  return it->second;
}

std::string CommandLine::value(const std::string& name, const std::string& fallback) const
{
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

namespace
{
/// `text` read whole by `parse` (std::stoi, std::stod), or nothing.
template <typename Number, typename Parse>
std::optional<Number> parseWhole(const std::string& text, Parse parse)
{
  std::size_t used = 0;
  try
  {
    const Number number = parse(text, &used);
    return used == text.size() && !text.empty() ? std::optional<Number>(number) : std::nullopt;
  }
  catch (const std::exception&)
  {
    return std::nullopt;
  }
}
} // namespace

int CommandLine::integer(const std::string& name, int fallback, int low, int high) const
{
  if (!has(name))
  {
    return fallback;
  }
  const std::string text = value(name, "");
  const auto number = parseWhole<int>(
    text, [](const std::string& t, std::size_t* used) { return std::stoi(t, used); });
  if (!number || *number < low || *number > high)
  {
    throw UsageError{"--" + name + " must be an integer from " + std::to_string(low) + " to " +
      std::to_string(high) + ", not '" + text + "'"};
  }
  return *number;
}

double CommandLine::real(const std::string& name, double fallback, double low, double high) const
{
  if (!has(name))
  {
    return fallback;
  }
  const std::string text = value(name, "");
  const auto number = parseWhole<double>(
    text, [](const std::string& t, std::size_t* used) { return std::stod(t, used); });
  if (!number || !std::isfinite(*number) || *number < low || *number > high)
  {
    const std::string range = high >= std::numeric_limits<double>::max()
      ? "of at least " + shown(low)
      : "from " + shown(low) + " to " + shown(high);
    throw UsageError{"--" + name + " must be a number " + range + ", not '" + text + "'"};
  }
  return *number;
}

bool CommandLine::toggle(const std::string& name, bool fallback) const
{
  if (has(name) && has("no-" + name))
  {
    throw UsageError{"--" + name + " and --no-" + name + " contradict each other"};
  }
  return has(name) ? true : has("no-" + name) ? false : fallback;
}

std::string CommandLine::choice(const std::string& name, const std::vector<std::string>& choices,
  const std::string& fallback) const
{
  const std::string chosen = value(name, fallback);
  if (std::find(choices.begin(), choices.end(), chosen) == choices.end())
  {
    std::string list;
    for (const auto& c : choices)
    {
      list += (list.empty() ? "" : ", ") + c;
    }
    throw UsageError{"--" + name + " must be one of " + list + ", not '" + chosen + "'"};
  }
  return chosen;
}

} // namespace densecorr::app
