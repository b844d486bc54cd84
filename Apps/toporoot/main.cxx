// toporoot: the command-line front end of the TopoRoot filters.
#include "Commands.h"
#include "HugePages.h"
#include "Pipeline.h"

#include <csignal>

int main(int argc, char** argv)
{
  // A full disk or a file size limit (ulimit -f) fails the write, which is
  // reported and leaves no partial file, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  toporootcli::restartWithHugePages(argv);
  toporootcli::installMessageCapture();
  return toporootcli::runCommandLine(toporootcli::Arguments(argv + 1, argv + argc));
}
