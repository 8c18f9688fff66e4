#include "output/RunToFolder.h"

#include <chrono>

namespace msts {

RunOutcome runToFolder(Simulation &simulation, const std::string &dir, RunSummary *summary, int lastStep,
                       const std::function<bool()> &cancelled)
{
    RunOutcome outcome;
    const auto started = std::chrono::steady_clock::now();
    Scenario written = simulation.scenario();
    if (lastStep >= 0 && lastStep < simulation.stepCount())
        written.time.durationS = lastStep * written.time.stepS; // run.json describes what was run
    RunWriter writer(dir);
    outcome.targetPath = writer.targetPath();
    auto fail = [&] {
        outcome.error = writer.errorString();
        return outcome;
    };
    if (!writer.open(written) || !writer.writeStep(simulation.initialRecord()))
        return fail();
    const int end = lastStep >= 0 ? std::min(lastStep, simulation.stepCount()) : simulation.stepCount();
    while (simulation.currentStep() < end) {
        if (cancelled && cancelled()) {
            outcome.cancelled = true;
            outcome.error = "cancelled";
            return outcome;
        }
        const StepRecord &record = simulation.step();
        if (summary)
            summary->add(record);
        if (!writer.writeStep(record))
            return fail();
    }
    RunInfo info;
    info.counters = simulation.counters();
    info.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!writer.commit(info))
        return fail();
    outcome.ok = true;
    outcome.warning = writer.warning();
    outcome.wallTimeS = info.wallTimeS;
    outcome.nonFiniteCells = writer.nonFiniteCells();
    outcome.nonFiniteByColumn = writer.nonFiniteByColumn();
    return outcome;
}

} // namespace msts
