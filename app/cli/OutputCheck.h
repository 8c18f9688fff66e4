#pragma once
// The check every writing command makes before any work: that --out may be written
// (AtomicFolder::preflight: not in the way, and the temporary folder can be made beside it), so
// that a study of hours is not thrown away at the end.
#include "output/OutputKinds.h"

#include <string>
#include <vector>

namespace msts::cli {

// -1 when `dir` may be written by an output of `kinds`; else the exit code, after printing
// "msts COMMAND: ERROR": kExitUsage (2) for a target in the way, kExitFailure (1) for one that
// cannot be written (permissions, a read-only file system).
int checkOutputFolder(const std::string &command, const std::string &dir, const std::vector<const OutputKind *> &kinds);

} // namespace msts::cli
