// Running VTK pipelines from the command line: progress bar and error capture.
#pragma once

#include <string>

class vtkAlgorithm;

namespace toporootcli
{

/// Routes VTK's error and warning text to the CLI: errors are kept (the first
/// one becomes the one-sentence message of a failed run), warnings are printed
/// as "toporoot: warning: ...". Installed once, at start-up.
void installMessageCapture();

/// Updates `algorithm` (and everything upstream of it), drawing a progress bar
/// on stderr when it is a terminal and `showProgress` is set. Throws RunError
/// with the first VTK error message if any stage fails.
void runPipeline(vtkAlgorithm* algorithm, bool showProgress);

/// The first VTK error captured since the last call ("" when none), for
/// code that runs a VTK writer itself.
std::string takeCapturedError();

} // namespace toporootcli
