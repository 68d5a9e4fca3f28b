// SPDX-License-Identifier: BSD-3-Clause
// The subcommands of `vtkcsg`, one source file each; the dispatcher lists them.
#ifndef vtkcsgCommands_h
#define vtkcsgCommands_h

#include <stdexcept>
#include <string>

namespace vtkcsg
{
/** Any failure: main prints the message as one line and exits with ExitCode. */
struct Error : std::runtime_error
{
  explicit Error(const std::string& message, int exitCode = 1)
    : std::runtime_error(message)
    , ExitCode(exitCode)
  {
  }
  int ExitCode;
};

/** A bad command line (exit code 2). */
struct UsageError : Error
{
  explicit UsageError(const std::string& message)
    : Error(message, 2)
  {
  }
};

/** `vtkcsg boolean ...`; argv[0] is "boolean". Returns the exit code. */
int RunBoolean(int argc, char* argv[]);

/** `vtkcsg scene ...`: writes a procedural paper scene. */
int RunScene(int argc, char* argv[]);

/** `vtkcsg optimize ...`: the CSG tree optimizer on a scene file. */
int RunOptimize(int argc, char* argv[]);

/** `vtkcsg render ...`: ray traces a scene file into an image (OpenGL or CPU). */
int RunRender(int argc, char* argv[]);

/** `vtkcsg view ...`: a scene in an interactive OpenGL window. */
int RunView(int argc, char* argv[]);

/** `vtkcsg visualhull ...`: the visual hull of calibrated silhouette images. */
int RunVisualHull(int argc, char* argv[]);

/** `vtkcsg views ...`: writes a synthetic visual hull dataset. */
int RunViews(int argc, char* argv[]);

/** `vtkcsg mesh ...`: the exact boundary mesh of a scene file. */
int RunMesh(int argc, char* argv[]);

/** `vtkcsg crop ...`: the points of a cloud inside a scene's solid or a closed mesh. */
int RunCrop(int argc, char* argv[]);

/** `vtkcsg surface ...`: a closed solid from a scanned point cloud. */
int RunSurface(int argc, char* argv[]);
}

#endif
