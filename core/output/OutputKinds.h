#pragma once
// The kinds of output folder msts writes, as an AtomicFolder needs to know them: the "format" and
// "version" their run.json records and the names of the files they hold. An AtomicFolder replaces
// an existing folder only when it provably is one of these (AtomicFolder.h), and removes a stale
// temporary folder only when it holds nothing but their files.
#include <QString>

#include <vector>

namespace msts {

struct OutputKind {
    const char *format = ""; // run.json "format"
    int version = 1;         // run.json "version"
    // True for a file this kind writes besides run.json (a plain name, no folders).
    bool (*isFile)(const QString &name) = nullptr;
};

// "msts-run" (RunWriter.h): tracks.csv, platforms.csv, measurements.csv, decisions.csv.
const OutputKind &runOutputKind();
// "msts-montecarlo" (MonteCarloWriter.h): summary.csv, per_step.csv.
const OutputKind &monteCarloStudyKind();
// "msts-montecarlo-shard" (MonteCarloWriter.h): blocks.csv, runs.csv.
const OutputKind &monteCarloShardKind();
// "msts-figures" (ui/figures/PaperFigures.h): P-trajectories.EXT, P-headings.EXT, P-error.EXT for
// a registered policy P, and comparison-rmse.EXT; EXT png or svg.
const OutputKind &figuresOutputKind();

// What `msts run` (and the app's run export) replaces: earlier runs.
std::vector<const OutputKind *> runOutputKinds();
// What `msts montecarlo` and `msts merge` replace: earlier studies and shards.
std::vector<const OutputKind *> monteCarloOutputKinds();
// What `msts figures` replaces: earlier figures folders.
std::vector<const OutputKind *> figuresOutputKinds();
// All four: the files a stale temporary folder of ours may hold.
std::vector<const OutputKind *> allOutputKinds();

} // namespace msts
