// SPDX-License-Identifier: GPL-3.0-or-later
// The subcommands of the densecorr app. Each takes its arguments (after the
// subcommand's name) and returns the exit status; it throws UsageError for a
// bad command line and densecorr::Error for bad input.
#ifndef densecorr_app_Commands_h
#define densecorr_app_Commands_h

#include <string>
#include <vector>

namespace densecorr::app
{

struct Command
{
  const char* name;
  const char* summary;
  const char* usage;
  int (*run)(const std::vector<std::string>& args);
};

int runCut(const std::vector<std::string>& args);
extern const char* const cutUsage;
int runFlatten(const std::vector<std::string>& args);
extern const char* const flattenUsage;
int runMap(const std::vector<std::string>& args);
extern const char* const mapUsage;
int runEvaluate(const std::vector<std::string>& args);
extern const char* const evaluateUsage;
int runSuite(const std::vector<std::string>& args);
extern const char* const suiteUsage;
int runBenchmark(const std::vector<std::string>& args);
extern const char* const benchmarkUsage;
int runTransfer(const std::vector<std::string>& args);
extern const char* const transferUsage;
int runMorph(const std::vector<std::string>& args);
extern const char* const morphUsage;
int runLandmarks(const std::vector<std::string>& args);
extern const char* const landmarksUsage;
int runBatch(const std::vector<std::string>& args);
extern const char* const batchUsage;

} // namespace densecorr::app

#endif
