// SPDX-License-Identifier: GPL-3.0-or-later
#include "CommandDispatch.h"

#include "CommandLine.h"
#include "Commands.h"
#include "Messages.h"

#include "densecorr/Mesh.h"

#include <algorithm>
#include <iostream>

// After a standard header, which defines __GLIBC__ where the C library is glibc.
#ifdef __GLIBC__
#include <malloc.h> // mallopt: glibc's allocator only
#endif

namespace densecorr::app
{

namespace
{
const Command commands[] = {
  {"map", "the dense correspondence of two meshes from landmarks and closed paths", mapUsage,
    &runMap},
  {"cut", "cut meshes along the closed paths of a landmark file into disk-like parts", cutUsage,
    &runCut},
  {"flatten", "flatten a disk mesh, or every part of a segmented mesh, with ABF++", flattenUsage,
    &runFlatten},
  {"evaluate", "measure a mapping: isopoint error, and error against ground truth", evaluateUsage,
    &runEvaluate},
  {"suite", "write the benchmark pairs with exact ground truth", suiteUsage, &runSuite},
  {"benchmark", "map and measure the suite's pairs, as a table", benchmarkUsage, &runBenchmark},
  {"transfer", "carry point and cell arrays from one mesh to the other through a map",
    transferUsage, &runTransfer},
  {"morph", "one mesh of a map at the other's shape, blended", morphUsage, &runMorph},
  {"landmarks",
    "convert a landmark file per mesh (3D Slicer markups, .fcsv, CSV) into one, and back",
    landmarksUsage, &runLandmarks},
  {"batch", "map one template to many targets, the template cut and flattened once", batchUsage,
    &runBatch},
};

void printHelp(std::ostream& out)
{
  out << "usage: densecorr <command> [arguments]\n\ncommands:\n";
  for (const auto& command : commands)
  {
    out << "  " << command.name << "\t" << command.summary << "\n";
  }
  out << "\n'densecorr help <command>' shows a command's arguments.\n";
}

const Command* findCommand(const std::string& name)
{
  for (const auto& command : commands)
  {
    if (name == command.name)
    {
      return &command;
    }
  }
  return nullptr;
}

/// The sparse factorisations allocate and free blocks of up to tens of
/// megabytes again and again; by default glibc maps each afresh, and the
/// page faults on the new pages took 15% of the 100k-vertex map's CPU time
/// (perf). Kept in the heap instead, they are reused. Other C libraries
/// (macOS, the BSDs, musl) have no mallopt, nor these settings: there the
/// allocator is left as it is.
void keepLargeBlocksInTheHeap()
{
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

/// Runs the command `command` with its arguments `args`.
int runFound(const Command& command, const std::vector<std::string>& args,
  const std::function<void()>& prepare, std::ostream& errors)
{
  if (std::find_if(args.begin(), args.end(),
        [](const std::string& arg) { return arg == "--help" || arg == "-h"; }) != args.end())
  {
    std::cout << command.usage;
    return 0;
  }
  prepare();
  try
  {
    return command.run(args);
  }
  catch (const UsageError& error)
  {
    errors << "densecorr " << command.name << ": " << error.message << "\n\n" << command.usage;
    return 2;
  }
  catch (const Error& error)
  {
    errors << "densecorr " << command.name << ": error: " << error.what() << std::endl;
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    errors << "densecorr " << command.name
           << ": error: out of memory (the inputs are too large for this machine's memory)"
           << std::endl;
    return 1;
  }
  catch (const std::exception& error)
  {
    const std::string vtkError = lastVTKError();
    errors << "densecorr " << command.name << ": internal error: " << error.what()
           << (vtkError.empty() ? "" : " (VTK: " + vtkError + ")") << std::endl;
    return 1;
  }
}
} // namespace

int runCommand(
  const std::vector<std::string>& args, const std::function<void()>& prepare, std::ostream& errors)
{
  keepLargeBlocksInTheHeap();
  if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h")
  {
    const Command* command = args.size() > 1 ? findCommand(args[1]) : nullptr;
    if (command)
    {
      std::cout << command->usage;
    }
    else
    {
      printHelp(args.empty() ? errors : std::cout);
    }
    return args.empty() ? 2 : 0;
  }
  const Command* command = findCommand(args[0]);
  if (!command)
  {
    errors << "densecorr: unknown command '" << args[0] << "'\n\n";
    printHelp(errors);
    return 2;
  }
  return runFound(*command, {args.begin() + 1, args.end()}, prepare, errors);
}

} // namespace densecorr::app
