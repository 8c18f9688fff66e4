#pragma once
// `msts merge`: shard folders of one Monte Carlo study (MonteCarloWriter.h) read back and
// combined into the whole study's MonteCarloData, from which summarizeMonteCarlo() gives the
// same summary.csv and per_step.csv as an unsharded run, bit for bit (FORMATS.md "Reduction
// order"): the block sums are read exactly and added in block order by the same code
// (MonteCarloData::addBlock). The shards' blocks.csv files are read side by side, block 0 from
// shard 0, block 1 from shard 1, ..., so memory holds one block at a time.
#include "output/MonteCarloWriter.h"

#include <string>
#include <vector>

namespace msts {

class MonteCarloMerger {
public:
    // Reads one shard folder's run.json and runs.csv. It must come from the same study as the
    // first one given (same scenario as resolved, seed, runs, policies, shard count and program
    // version), be a shard not given before, and list exactly its blocks. False with a message
    // naming the folder (and the file and line) otherwise; the merger is then unusable.
    bool add(const std::string &dir);
    // After the last add(): checks that every shard 0..N-1 was given and adds the blocks of
    // their blocks.csv files in block order (each file must hold exactly its blocks).
    bool finish();

    const MonteCarloData &data() const { return m_data; }
    // The study's provenance: scenario, policies, runs, and the shards in mergedFrom (by index).
    const MonteCarloProvenance &provenance() const { return m_provenance; }
    const std::string &errorString() const { return m_error; }

private:
    bool fail(const std::string &message);

    MonteCarloData m_data;
    MonteCarloProvenance m_provenance;
    std::string m_scenarioJson; // compact JSON of the first shard's scenario
    std::string m_programVersion;
    std::string m_firstPath;
    std::vector<std::string> m_shardPaths;               // per shard index as given, empty until given
    std::vector<MonteCarloProvenance::Source> m_sources; // per shard index; path absolute
    std::string m_error;
    bool m_started = false;
    bool m_failed = false;
};

} // namespace msts
