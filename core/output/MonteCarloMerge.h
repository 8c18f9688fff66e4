#pragma once
// `msts merge`: shard folders of one Monte Carlo study (MonteCarloWriter.h) read back and
// combined into the whole study's MonteCarloData, from which summarizeMonteCarlo() gives the
// same summary.csv and per_step.csv as an unsharded run, bit for bit (FORMATS.md "Reduction
// order"): the block sums are read exactly and added in block order by the same code
// (MonteCarloData::addBlock). The shards' blocks.csv files are read side by side, block 0 from
// shard 0, block 1 from shard 1, ..., so memory holds one block at a time.
#include "output/MonteCarloWriter.h"
#include "sim/MonteCarlo.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <map>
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
    // True when the failure is a shard file no genuine shard holds (a count out of range or
    // inconsistent with the files, a malformed or impossible number): invalid input, exit 2.
    bool invalidInput() const { return m_invalid; }

private:
    // One row of a shard's runs.csv, kept until finish() (see m_runRows).
    struct RunRow {
        MonteCarloRunValues values;
        double computeUs = 0.0;
    };

    // What a shard folder's run.json says, its counts checked (add's first part).
    struct ShardHeader {
        QString folder;      // absolute
        std::string name;    // as given
        std::string runFile; // folder/run.json
        QByteArray bytes;    // run.json's text, for line numbers in messages
        QJsonObject run;
        std::int64_t runs = 0;
        std::int64_t steps = 0;
        std::vector<std::string> policies;
        MonteCarloShard shard;
    };

    // The parts of add(), in order; each false after fail() or failInvalid().
    bool readShardHeader(const std::string &dir, ShardHeader &header);
    // The first shard fixes the study (its scenario must load); the others must match it.
    bool joinStudy(const ShardHeader &header);
    // run.json lists exactly the shard's blocks, and blocks.csv holds their rows.
    bool checkBlocks(const ShardHeader &header, const std::vector<int> &blocks, const std::string &shardName);
    bool readRunRows(const ShardHeader &header, const std::vector<int> &blocks, std::vector<RunRow> &rows);

    // The parts of finish(), in order; each bool one false after fail() or failInvalid().
    // Every shard 0..N-1 was given (else the message names up to 20 missing ones).
    bool checkEveryShardGiven();
    // Allocates the study's vectors and moves the kept runs.csv rows into them, shard by shard.
    void placeRunRows();
    // Reads the shards' blocks.csv side by side and adds the blocks in block order (addBlock).
    bool addBlocksInOrder();
    // The merged study's block list (every block) and provenance (the shards, their most threads).
    void recordMergedProvenance();

    bool fail(const std::string &message);
    bool failInvalid(const std::string &message);

    // m_data holds the study's shape from the first add(), but its vectors, whose sizes the
    // run.json of one shard only claims, are allocated in finish(), once every shard's files have
    // been read and hold the rows those sizes imply. Until then each shard's runs.csv rows wait
    // here, in file order: memory follows what the files hold, not what run.json says.
    MonteCarloData m_data;
    MonteCarloProvenance m_provenance;
    std::string m_scenarioJson; // compact JSON of the first shard's scenario
    std::string m_programVersion;
    std::string m_firstPath;
    int m_shardCount = 0;
    std::map<int, std::string> m_shardPaths;               // per shard index given, as given
    std::map<int, MonteCarloProvenance::Source> m_sources; // per shard index given; path absolute
    std::map<int, std::vector<RunRow>> m_runRows;          // per shard index given
    std::string m_error;
    bool m_started = false;
    bool m_failed = false;
    bool m_invalid = false;
};

} // namespace msts
