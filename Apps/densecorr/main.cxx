// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr: dense correspondence between two surface meshes, from the
// command line. `densecorr help` lists the subcommands.
#include "CommandLine.h"
#include "Commands.h"
#include "Messages.h"
#include "Output.h"

#include "densecorr/Mesh.h"

#include <algorithm>
#include <cstring>
#include <iostream>

// After a standard header, which defines __GLIBC__ where the C library is glibc.
#ifdef __GLIBC__
#include <malloc.h> // mallopt: glibc's allocator only
#endif

namespace
{
using densecorr::app::Command;

const Command commands[] = {
  {"map", "the dense correspondence of two meshes from landmarks and closed paths",
    densecorr::app::mapUsage, &densecorr::app::runMap},
  {"cut", "cut meshes along the closed paths of a landmark file into disk-like parts",
    densecorr::app::cutUsage, &densecorr::app::runCut},
  {"flatten", "flatten a disk mesh, or every part of a segmented mesh, with ABF++",
    densecorr::app::flattenUsage, &densecorr::app::runFlatten},
  {"evaluate", "measure a mapping: isopoint error, and error against ground truth",
    densecorr::app::evaluateUsage, &densecorr::app::runEvaluate},
  {"suite", "write the benchmark pairs with exact ground truth", densecorr::app::suiteUsage,
    &densecorr::app::runSuite},
  {"benchmark", "map and measure the suite's pairs, as a table", densecorr::app::benchmarkUsage,
    &densecorr::app::runBenchmark},
  {"transfer", "carry point and cell arrays from one mesh to the other through a map",
    densecorr::app::transferUsage, &densecorr::app::runTransfer},
  {"morph", "one mesh of a map at the other's shape, blended", densecorr::app::morphUsage,
    &densecorr::app::runMorph},
  {"landmarks",
    "convert a landmark file per mesh (3D Slicer markups, .fcsv, CSV) into one, and back",
    densecorr::app::landmarksUsage, &densecorr::app::runLandmarks},
  {"batch", "map one template to many targets, the template cut and flattened once",
    densecorr::app::batchUsage, &densecorr::app::runBatch},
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
} // namespace

int main(int argc, char* argv[])
{
  keepLargeBlocksInTheHeap();
  if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help") ||
    !std::strcmp(argv[1], "-h"))
  {
    const Command* command = argc > 2 ? findCommand(argv[2]) : nullptr;
    if (command)
    {
      std::cout << command->usage;
    }
    else
    {
      printHelp(argc < 2 ? std::cerr : std::cout);
    }
    return argc < 2 ? 2 : 0;
  }
  const Command* command = findCommand(argv[1]);
  if (!command)
  {
    std::cerr << "densecorr: unknown command '" << argv[1] << "'\n\n";
    printHelp(std::cerr);
    return 2;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (std::find_if(args.begin(), args.end(),
        [](const std::string& arg) { return arg == "--help" || arg == "-h"; }) != args.end())
  {
    std::cout << command->usage;
    return 0;
  }
  densecorr::app::removeStagedOutputsOnSignals();
  densecorr::app::routeVTKMessages();
  try
  {
    return command->run(args);
  }
  catch (const densecorr::app::UsageError& error)
  {
    std::cerr << "densecorr " << command->name << ": " << error.message << "\n\n" << command->usage;
    return 2;
  }
  catch (const densecorr::Error& error)
  {
    std::cerr << "densecorr " << command->name << ": error: " << error.what() << std::endl;
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "densecorr " << command->name
              << ": error: out of memory (the inputs are too large for this machine's memory)"
              << std::endl;
    return 1;
  }
  catch (const std::exception& error)
  {
    const std::string vtkError = densecorr::app::lastVTKError();
    std::cerr << "densecorr " << command->name << ": internal error: " << error.what()
              << (vtkError.empty() ? "" : " (VTK: " + vtkError + ")") << std::endl;
    return 1;
  }
}
