#pragma once
// One run written as a run folder (FORMATS.md "Run output"): the loop that the command line's
// `run` and the app's "Export run data" share.
#include "sim/RunSummary.h"
#include "output/RunWriter.h"
#include "sim/Simulation.h"

#include <functional>
#include <string>

namespace msts {

struct RunOutcome {
    bool ok = false;
    bool cancelled = false; // `cancelled` returned true before the folder was published
    std::string error;      // names the file or folder when !ok
    std::string warning;    // when ok: what could not be cleaned up (AtomicFolder::warning())
    std::string targetPath; // absolute
    double wallTimeS = 0.0;
    std::int64_t nonFiniteCells = 0; // cells written empty because not finite, in all ...
    std::vector<NonFiniteColumn> nonFiniteByColumn; // ... and by column (RunWriter)
};

// Steps `simulation` from where it is (normally step 0) to its end, or to lastStep when that is
// >= 0, writing every record into `dir` (published atomically; nothing is left behind on failure
// or when `cancelled` returns true). `summary`, if given, receives steps 1..K.
RunOutcome runToFolder(Simulation &simulation, const std::string &dir, RunSummary *summary = nullptr,
                       int lastStep = -1, const std::function<bool()> &cancelled = {});

} // namespace msts
