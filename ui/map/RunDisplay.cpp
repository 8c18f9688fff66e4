#include "RunDisplay.h"

#include "MapCoordinates.h"
#include "MapStyle.h"
#include "RunHistory.h"
#include "filter/Ekf.h"
#include "sim/TargetMotion.h"

#include <algorithm>

namespace msts::ui::map {
namespace {

// The k-th platform of the run's step shown (transmitters first, then receivers), if any.
const PlatformRecord *platformAt(const RunHistory *run, int k)
{
    if (!run)
        return nullptr;
    const StepRecord &shown = run->shown();
    return k >= 0 && k < static_cast<int>(shown.platforms.size()) ? &shown.platforms[k] : nullptr;
}

} // namespace

std::vector<PlatformDisplay> transmitterDisplays(const Scenario &s, const RunHistory *run)
{
    const int runTransmitters = run ? run->transmitterCount() : 0;
    std::vector<PlatformDisplay> displays;
    for (std::size_t j = 0; j < s.transmitters.size(); ++j) {
        const Transmitter &tx = s.transmitters[j];
        PlatformDisplay d;
        d.name = QString::fromStdString(tx.name);
        d.positionM = tx.positionM;
        d.color = style::transmitter();
        if (const PlatformRecord *p = static_cast<int>(j) < runTransmitters ? platformAt(run, static_cast<int>(j)) : nullptr)
            d.positionM = p->positionM;
        displays.push_back(d);
    }
    return displays;
}

std::vector<PlatformDisplay> receiverDisplays(const Scenario &s, const RunHistory *run)
{
    const int runTransmitters = run ? run->transmitterCount() : 0;
    const int runReceivers = run ? run->receiverCount() : 0;
    std::vector<PlatformDisplay> displays;
    for (std::size_t i = 0; i < s.receivers.size(); ++i) {
        const Receiver &rx = s.receivers[i];
        PlatformDisplay d;
        d.name = QString::fromStdString(rx.name);
        d.positionM = rx.positionM;
        d.headingDeg = rx.headingDeg;
        d.speedMps = rx.mobile ? rx.speedMps : 0.0;
        d.mobile = rx.mobile;
        d.color = style::receiverColor(static_cast<int>(i));
        const int k = runTransmitters + static_cast<int>(i);
        if (const PlatformRecord *p = static_cast<int>(i) < runReceivers ? platformAt(run, k) : nullptr) {
            d.positionM = p->positionM;
            d.headingDeg = p->headingDeg.value_or(d.headingDeg);
            d.speedMps = p->velocityMps.norm();
        }
        displays.push_back(d);
    }
    return displays;
}

std::vector<PlatformDisplay> targetDisplays(const Scenario &s, const RunHistory *run)
{
    const StepRecord *latest = run ? &run->shown() : nullptr;
    std::vector<PlatformDisplay> displays;
    for (std::size_t t = 0; t < s.targets.size(); ++t) {
        const Target &target = s.targets[t];
        PlatformDisplay d;
        d.name = QString::fromStdString(target.name);
        d.positionM = target.positionM;
        d.headingDeg = target.headingDeg;
        d.speedMps = target.speedMps;
        d.color = style::targetColor(static_cast<int>(t));
        if (latest && t < latest->tracks.size() && static_cast<int>(t) < run->targetCount()) {
            const Vec4 &truth = latest->tracks[t].truth;
            d.positionM = positionOf(truth);
            const Vec2 v = velocityOf(truth);
            d.speedMps = v.norm();
            if (d.speedMps > 0.0)
                d.headingDeg = headingDegOf(v);
        }
        if (run && t < run->health().size()) {
            const TrackState state = run->shownState(static_cast<int>(t));
            if (state != TrackState::Tracking) {
                d.status = QObject::tr(trackStateName(state));
                d.statusColor = state == TrackState::Diverged ? style::diverged() : style::overconfident();
            }
        }
        displays.push_back(d);
    }
    return displays;
}

std::vector<Vec2> plannedTargetPath(const Target &target, const TimeConfig &time)
{
    std::vector<Vec2> path;
    if (target.manoeuvres.empty())
        return path;
    const Mat4 A = transitionMatrix(time.stepS);
    Vec4 x = target.initialState();
    path.push_back(positionOf(x));
    const int steps = std::min(time.steps(), kMaxPlannedSteps);
    for (int k = 1; k <= steps; ++k) {
        x = truthStep(target, x, time.timeAt(k), time.stepS, A);
        path.push_back(positionOf(x));
    }
    return path;
}

std::vector<RangeChannel> rangeChannels(const Scenario &s, const RunHistory *run)
{
    std::vector<RangeChannel> channels;
    if (run) {
        // Channels as the run has them at the step shown, through its estimate.
        const StepRecord &latest = run->shown();
        const int M = run->transmitterCount();
        const int N = run->receiverCount();
        const int T = std::min<int>(run->targetCount(), static_cast<int>(latest.tracks.size()));
        if (static_cast<int>(latest.platforms.size()) >= M + N)
            for (int t = 0; t < T; ++t)
                for (int j = 0; j < M; ++j)
                    for (int i = 0; i < N; ++i)
                        channels.push_back({latest.platforms[j].positionM, latest.platforms[M + i].positionM,
                                            positionOf(latest.tracks[t].estimate), style::receiverColor(i)});
        return channels;
    }
    for (std::size_t t = 0; t < s.targets.size(); ++t)
        for (std::size_t j = 0; j < s.transmitters.size(); ++j)
            for (std::size_t i = 0; i < s.receivers.size(); ++i)
                channels.push_back({s.transmitters[j].positionM, s.receivers[i].positionM, s.targets[t].positionM,
                                    style::receiverColor(static_cast<int>(i))});
    return channels;
}

} // namespace msts::ui::map
