// The options of the whole analysis, shared by `analyze` and `batch`.
#pragma once

class vtkRootAnalysis;

namespace toporootcli
{
class CommandLine;

/// --S, --N, --K, --downsample, --no-fill-hollow, the simplification's,
/// skeleton's and hierarchy's options, --unit.
void addAnalysisOptions(CommandLine& cl);

/// Checks the parsed options (UsageError with one sentence) and sets them on `analysis`.
void configureAnalysis(const CommandLine& cl, vtkRootAnalysis* analysis);

} // namespace toporootcli
