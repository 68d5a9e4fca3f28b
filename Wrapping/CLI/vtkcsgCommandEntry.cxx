// SPDX-License-Identifier: BSD-3-Clause
// The entry point of one command's module (VTKCSG_COMMAND, set by vtkcsg_add_command): runs it
// and turns what it throws into one error line and its exit code, inside the module.
#include "vtkcsgCommands.h"

#include <iostream>

extern "C" __attribute__((visibility("default"))) int vtkcsgRunCommand(int argc, char* argv[])
{
  try
  {
    return vtkcsg::VTKCSG_COMMAND(argc, argv);
  }
  catch (const vtkcsg::Error& error)
  {
    std::cerr << "vtkcsg " << argv[0] << ": error: " << error.what() << std::endl;
    return error.ExitCode;
  }
  catch (const std::exception& error)
  {
    std::cerr << "vtkcsg " << argv[0] << ": error: " << error.what() << std::endl;
    return 1;
  }
}
