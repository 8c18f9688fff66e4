#pragma once
// Writes one run's output folder (FORMATS.md "Run output"): tracks.csv, platforms.csv,
// measurements.csv and decisions.csv, streamed as the steps arrive, and run.json at the end.
//
// Publication is atomic (AtomicFolder.h). open() creates a temporary folder beside the target
// (same parent, ".NAME.tmp-XXXXXX"); every file is written there; commit() puts it in place in one
// step (renameat2: RENAME_NOREPLACE, or RENAME_EXCHANGE over an existing target, whose old
// contents are then deleted). An existing target is replaced only when it is empty or provably an
// earlier run folder: a real folder whose run.json parses as a JSON object with "format":
// "msts-run" and "version": 1, holding nothing but regular files named tracks.csv,
// platforms.csv, measurements.csv, decisions.csv and run.json. Anything else is in the way and
// open() fails, naming it, before any step is written, and touches nothing. Without a successful
// commit() (a failure, a cancellation or destruction) the temporary folder is removed and nothing
// is left behind. Folders get mode 0777 & ~umask, files 0666 & ~umask.
//
// No NaN or infinity reaches a file: a non-finite number is written as an empty cell and counted
// (run.json counters.nonfinite_cells, and by column in counters.nonfinite_by_column).
#include "output/CsvRow.h"
#include "sim/Simulation.h"
#include "sim/StepRecord.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace msts {

// What run.json records besides the scenario.
struct RunInfo {
    std::uint64_t runIndex = 0;
    RunCounters counters;
    double wallTimeS = 0.0;
};

class RunWriter {
public:
    // targetDir: the folder the run is published as (created with its parents if needed).
    explicit RunWriter(const std::string &targetDir);
    ~RunWriter();
    RunWriter(const RunWriter &) = delete;
    RunWriter &operator=(const RunWriter &) = delete;

    // Creates the temporary folder and writes the CSV headers. scenario: as resolved (for a run,
    // Simulation::scenario(), whose policy.name is the policy that ran). False on failure.
    bool open(const Scenario &scenario);
    // Appends one step's rows (step 0: tracks and platforms only). False on a write failure.
    bool writeStep(const StepRecord &record);
    // Writes run.json and publishes the folder. False on failure (then nothing is left behind).
    bool commit(const RunInfo &info);

    // The absolute path of the target folder.
    const std::string &targetPath() const;
    // Why the last call failed: names the file or folder.
    const std::string &errorString() const;
    // After a successful commit(): what could not be cleaned up (the old contents of a replaced
    // folder), or empty.
    const std::string &warning() const;
    // Cells written empty because the value was not finite: in all, and by column (the columns
    // with at least one, in FORMATS.md's order of files and columns).
    std::int64_t nonFiniteCells() const;
    std::vector<NonFiniteColumn> nonFiniteByColumn() const;
    // Steps written after step 0.
    int stepsWritten() const;

    // The file names, in the order FORMATS.md lists them.
    static const char *const kTracksFile;
    static const char *const kPlatformsFile;
    static const char *const kMeasurementsFile;
    static const char *const kDecisionsFile;
    static const char *const kRunFile;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace msts
