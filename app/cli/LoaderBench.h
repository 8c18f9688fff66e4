#pragma once
// msts bench --loader: the scenario loader's wall time and peak memory on large generated inputs
// (issue 8, point 6), each case in a child process of its own so that one case's peak does not
// hide another's.
#include <string>

namespace msts::cli {

// Generates the inputs in a temporary folder, loads each in a forked child (loadScenarioFile, as
// `msts validate` does) and prints one row per case. Returns an exit code.
int runLoaderBench();

} // namespace msts::cli
