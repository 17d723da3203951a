// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr: dense correspondence between two surface meshes, from the
// command line. `densecorr help` lists the subcommands.
#include "CommandDispatch.h"
#include "Messages.h"
#include "Output.h"

#include "densecorr/Memory.h"

#include <iostream>

int main(int argc, char* argv[])
{
  densecorr::keepFreedMemoryForReuse();
  return densecorr::app::runCommand(
    {argv + 1, argv + argc},
    []
    {
      densecorr::app::removeStagedOutputsOnSignals();
      densecorr::app::routeVTKMessages();
    },
    std::cerr);
}
