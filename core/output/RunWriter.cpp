#include "output/RunWriter.h"

#include "model/QtStrings.h"
#include "model/WriteError.h"
#include "output/AtomicFolder.h"
#include "output/CsvRow.h"
#include "output/OutputKinds.h"
#include "scenario/ScenarioIo.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <array>
#include <cerrno>
#include <cmath>

namespace msts {

const char *const RunWriter::kTracksFile = "tracks.csv";
const char *const RunWriter::kPlatformsFile = "platforms.csv";
const char *const RunWriter::kMeasurementsFile = "measurements.csv";
const char *const RunWriter::kDecisionsFile = "decisions.csv";
const char *const RunWriter::kRunFile = "run.json";

namespace {

// The headers of FORMATS.md, exactly.
const char *const kTracksHeader =
    "step,time_s,target,true_x_m,true_y_m,true_vx_mps,true_vy_mps,est_x_m,est_y_m,est_vx_mps,est_vy_mps,"
    "cov_00,cov_01,cov_02,cov_03,cov_11,cov_12,cov_13,cov_22,cov_23,cov_33,pos_err_m,vel_err_mps,nees,pcrlb_pos_m\n";
const char *const kPlatformsHeader = "step,time_s,platform,kind,x_m,y_m,vx_mps,vy_mps,heading_deg\n";
const char *const kMeasurementsHeader =
    "step,time_s,target,transmitter,receiver,status,delay_s,doppler_hz,sigma_delay_s,sigma_doppler_hz,snr_db\n";
const char *const kDecisionsHeader = "step,time_s,policy,cost_kind,cost,compute_us\n";

// The headers in the order RunWriter::Impl::files holds the files, with the names the files get
// in run.json's nonfinite_by_column ("tracks.nees": tracks.csv's column nees).
const std::array<std::pair<const char *, const char *>, 4> kNamedHeaders{{
    {"tracks", kTracksHeader},
    {"platforms", kPlatformsHeader},
    {"measurements", kMeasurementsHeader},
    {"decisions", kDecisionsHeader},
}};

// A buffer is handed to its file once it holds this much.
constexpr std::size_t kFlushBytes = 1 << 18;


// One output CSV: the rows of a few steps, handed to the file in large blocks.
struct CsvFile {
    QFile file;
    std::string buffer;
    std::vector<std::int64_t> nonFinite; // cells written empty because not finite, by column
};

} // namespace

struct RunWriter::Impl {
    explicit Impl(const std::string &targetDir)
        : folder(targetDir, runOutputKinds()), target(folder.target()), targetPath(target.toStdString())
    {
    }

    AtomicFolder folder;
    QString target; // absolute, clean
    std::string targetPath;
    std::array<CsvFile, 4> files; // tracks, platforms, measurements, decisions
    Scenario scenario;
    std::vector<std::string> targetNames, transmitterNames, receiverNames; // CSV-quoted
    std::string policyName;
    std::string error;
    int steps = 0;
    bool opened = false;
    bool failed = false;
    bool committed = false;

    CsvFile &tracks() { return files[0]; }
    CsvFile &platforms() { return files[1]; }
    CsvFile &measurements() { return files[2]; }
    CsvFile &decisions() { return files[3]; }

    // A step's rows of each file (writeStep's parts).
    void appendTrackRows(const StepRecord &record);
    void appendPlatformRows(const StepRecord &record);
    void appendMeasurementRows(const StepRecord &record);
    void appendDecisionRow(const StepRecord &record);

    // Records the error and discards the temporary folder: a failed run leaves nothing behind.
    bool fail(const QString &message)
    {
        error = message.toStdString();
        failed = true;
        for (CsvFile &f : files)
            f.file.close();
        folder.discard();
        return false;
    }

    // errno is read first: a short write (a full disk) leaves QFile without an error of its own.
    bool writeFailed(CsvFile &f)
    {
        const int saved = errno;
        return fail(QStringLiteral("%1: cannot write: %2").arg(f.file.fileName(), writeErrorText(f.file, saved)));
    }

    bool hand(CsvFile &f)
    {
        if (f.buffer.empty())
            return true;
        errno = 0;
        const qint64 written = f.file.write(f.buffer.data(), static_cast<qint64>(f.buffer.size()));
        if (written != static_cast<qint64>(f.buffer.size()))
            return writeFailed(f);
        f.buffer.clear();
        return true;
    }
};

RunWriter::RunWriter(const std::string &targetDir) : m_impl(std::make_unique<Impl>(targetDir)) {}

RunWriter::~RunWriter()
{
    // Without a commit the temporary folder goes (QTemporaryDir's auto-remove), files closed first.
    for (CsvFile &f : m_impl->files)
        f.file.close();
    m_impl->folder.discard();
}

const std::string &RunWriter::targetPath() const { return m_impl->targetPath; }
const std::string &RunWriter::errorString() const { return m_impl->error; }
const std::string &RunWriter::warning() const { return m_impl->folder.warning(); }
std::int64_t RunWriter::nonFiniteCells() const
{
    std::int64_t total = 0;
    for (const CsvFile &f : m_impl->files)
        for (const std::int64_t cells : f.nonFinite)
            total += cells;
    return total;
}

std::vector<NonFiniteColumn> RunWriter::nonFiniteByColumn() const
{
    std::vector<NonFiniteColumn> columns;
    for (std::size_t f = 0; f < kNamedHeaders.size(); ++f)
        appendNonFiniteColumns(kNamedHeaders[f].first, kNamedHeaders[f].second, m_impl->files[f].nonFinite, columns);
    return columns;
}
int RunWriter::stepsWritten() const { return m_impl->steps; }

bool RunWriter::open(const Scenario &scenario)
{
    Impl &d = *m_impl;
    if (d.opened)
        return d.fail(QStringLiteral("%1: already open").arg(d.target));
    d.opened = true;
    if (!d.folder.create())
        return d.fail(qs(d.folder.errorString()));

    d.scenario = scenario;
    for (const Target &t : scenario.targets)
        d.targetNames.push_back(csvField(t.name));
    for (const Transmitter &t : scenario.transmitters)
        d.transmitterNames.push_back(csvField(t.name));
    for (const Receiver &r : scenario.receivers)
        d.receiverNames.push_back(csvField(r.name));
    d.policyName = csvField(scenario.policy.name);

    const std::array<std::pair<const char *, const char *>, 4> layout{{
        {kTracksFile, kTracksHeader},
        {kPlatformsFile, kPlatformsHeader},
        {kMeasurementsFile, kMeasurementsHeader},
        {kDecisionsFile, kDecisionsHeader},
    }};
    for (std::size_t f = 0; f < layout.size(); ++f) {
        CsvFile &file = d.files[f];
        file.file.setFileName(d.folder.filePath(QLatin1String(layout[f].first)));
        errno = 0;
        if (!file.file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
            const int saved = errno;
            return d.fail(QStringLiteral("%1: cannot create: %2").arg(file.file.fileName(), writeErrorText(file.file, saved)));
        }
        file.buffer = layout[f].second;
    }
    return true;
}

// One row of tracks.csv per target.
void RunWriter::Impl::appendTrackRows(const StepRecord &record)
{
    const std::size_t T = targetNames.size();
    std::string &out = tracks().buffer;
    for (std::size_t t = 0; t < T; ++t) {
        const TrackRecord &tr = record.tracks[t];
        CsvRow row(out, &tracks().nonFinite);
        row.integer(record.step).number(record.timeS).field(targetNames[t]);
        for (int s = 0; s < 4; ++s)
            row.number(tr.truth[s]);
        for (int s = 0; s < 4; ++s)
            row.number(tr.estimate[s]);
        for (int a = 0; a < 4; ++a)
            for (int b = a; b < 4; ++b)
                row.number(tr.covariance(a, b)); // upper triangle, row by row
        row.number(tr.positionErrorM).number(tr.velocityErrorMps).number(tr.nees).number(tr.pcrlbPositionM);
        row.end();
    }
}

// One row of platforms.csv per transmitter, then per receiver.
void RunWriter::Impl::appendPlatformRows(const StepRecord &record)
{
    const std::size_t M = transmitterNames.size();
    const std::size_t N = receiverNames.size();
    std::string &out = platforms().buffer;
    for (std::size_t p = 0; p < M + N; ++p) {
        const PlatformRecord &pr = record.platforms[p];
        const bool transmitter = p < M;
        CsvRow row(out, &platforms().nonFinite);
        row.integer(record.step)
            .number(record.timeS)
            .field(transmitter ? transmitterNames[p] : receiverNames[p - M])
            .field(transmitter ? "transmitter" : "receiver")
            .number(pr.positionM.x())
            .number(pr.positionM.y())
            .number(pr.velocityMps.x())
            .number(pr.velocityMps.y());
        if (pr.headingDeg)
            row.number(*pr.headingDeg);
        else
            row.empty();
        row.end();
    }
}

// One row of measurements.csv per target, transmitter and receiver (channel-major as recorded).
void RunWriter::Impl::appendMeasurementRows(const StepRecord &record)
{
    const std::size_t T = targetNames.size();
    const std::size_t M = transmitterNames.size();
    const std::size_t N = receiverNames.size();
    std::string &out = measurements().buffer;
    for (std::size_t t = 0; t < T; ++t)
        for (std::size_t j = 0; j < M; ++j)
            for (std::size_t i = 0; i < N; ++i) {
                const MeasurementRecord &mr = record.measurements[(t * M + j) * N + i];
                CsvRow row(out, &measurements().nonFinite);
                row.integer(record.step)
                    .number(record.timeS)
                    .field(targetNames[t])
                    .field(transmitterNames[j])
                    .field(receiverNames[i]);
                if (mr.ok)
                    row.field("ok")
                        .number(mr.delayS)
                        .number(mr.dopplerHz)
                        .number(mr.sigmaDelayS)
                        .number(mr.sigmaDopplerHz)
                        .number(mr.snrDb);
                else
                    row.field("excluded").empty(5);
                row.end();
            }
}

// The step's row of decisions.csv.
void RunWriter::Impl::appendDecisionRow(const StepRecord &record)
{
    CsvRow row(decisions().buffer, &decisions().nonFinite);
    row.integer(record.step).number(record.timeS).field(policyName);
    if (record.costKind == CostKind::None)
        row.empty(2);
    else // a cost that is not finite: the kind stays, the cost cell is empty and counted
        row.field(costKindName(record.costKind)).number(record.cost);
    row.number(record.computeUs);
    row.end();
}

bool RunWriter::writeStep(const StepRecord &record)
{
    Impl &d = *m_impl;
    if (d.failed)
        return false;
    if (!d.opened || d.committed || !d.folder.isCreated())
        return d.fail(QStringLiteral("%1: writer is not open").arg(d.target));
    const std::size_t T = d.targetNames.size();
    const std::size_t M = d.transmitterNames.size();
    const std::size_t N = d.receiverNames.size();
    const bool initial = record.step == 0;
    if (record.tracks.size() != T || record.platforms.size() != M + N
        || (!initial && record.measurements.size() != T * M * N))
        return d.fail(QStringLiteral("%1: step %2 does not match the scenario's targets and platforms")
                          .arg(d.target)
                          .arg(record.step));

    d.appendTrackRows(record);
    d.appendPlatformRows(record);
    if (!initial) { // step 0 has neither measurements nor a decision
        d.appendMeasurementRows(record);
        d.appendDecisionRow(record);
        ++d.steps;
    }

    for (CsvFile &f : d.files)
        if (f.buffer.size() >= kFlushBytes && !d.hand(f))
            return false;
    return true;
}

bool RunWriter::commit(const RunInfo &info)
{
    Impl &d = *m_impl;
    if (d.failed)
        return false;
    if (!d.opened || d.committed || !d.folder.isCreated())
        return d.fail(QStringLiteral("%1: writer is not open").arg(d.target));
    for (CsvFile &f : d.files) {
        if (!d.hand(f))
            return false;
        errno = 0;
        if (!f.file.flush())
            return d.writeFailed(f);
        f.file.close();
        if (f.file.error() != QFileDevice::NoError)
            return d.writeFailed(f);
    }

    QJsonObject counters;
    counters[QStringLiteral("excluded_channels")] = static_cast<qint64>(info.counters.excludedChannels);
    counters[QStringLiteral("prior_fallbacks")] = static_cast<qint64>(info.counters.priorFallbacks);
    counters[QStringLiteral("rejected_updates")] = static_cast<qint64>(info.counters.rejectedUpdates);
    counters[QStringLiteral("invalid_headings")] = static_cast<qint64>(info.counters.invalidHeadings);
    counters[QStringLiteral("constraint_fallbacks")] = static_cast<qint64>(info.counters.constraintFallbacks);
    counters[QStringLiteral("nonfinite_cells")] = static_cast<qint64>(nonFiniteCells());
    QJsonObject byColumn;
    for (const NonFiniteColumn &column : nonFiniteByColumn())
        byColumn[qs(column.column)] = static_cast<qint64>(column.cells);
    counters[QStringLiteral("nonfinite_by_column")] = byColumn;
    QJsonArray targets;
    for (std::size_t t = 0; t < d.scenario.targets.size(); ++t) {
        QJsonObject target;
        target[QStringLiteral("name")] = qs(d.scenario.targets[t].name);
        target[QStringLiteral("diverged")] = t < info.counters.diverged.size() && info.counters.diverged[t] != 0;
        targets.append(target);
    }
    QJsonObject run;
    run[QStringLiteral("format")] = QStringLiteral("msts-run");
    run[QStringLiteral("version")] = 1;
    run[QStringLiteral("program")] = QStringLiteral("msts");
    run[QStringLiteral("program_version")] = QStringLiteral(MSTS_VERSION);
    run[QStringLiteral("seed")] = static_cast<qint64>(d.scenario.seed);
    run[QStringLiteral("run_index")] = static_cast<qint64>(info.runIndex);
    run[QStringLiteral("policy")] = qs(d.scenario.policy.name);
    run[QStringLiteral("steps")] = d.steps;
    run[QStringLiteral("scenario")] = scenarioToJson(d.scenario);
    run[QStringLiteral("counters")] = counters;
    run[QStringLiteral("targets")] = targets;
    // The airspace's outcome (MODEL.md 11), only for a scenario that has one.
    if (!d.scenario.airspace.noFly.empty() && std::isfinite(info.counters.minZoneClearanceM))
        run[QStringLiteral("min_zone_clearance_m")] = info.counters.minZoneClearanceM;
    if (d.scenario.airspace != Airspace{} && std::isfinite(info.counters.minSeparationSeenM))
        run[QStringLiteral("min_separation_seen_m")] = info.counters.minSeparationSeenM;
    run[QStringLiteral("wall_time_s")] = std::isfinite(info.wallTimeS) ? info.wallTimeS : 0.0;

    QString error;
    if (!writeWholeFile(d.folder.filePath(QLatin1String(kRunFile)), QJsonDocument(run).toJson(QJsonDocument::Indented), error))
        return d.fail(error);

    if (!d.folder.commit())
        return d.fail(qs(d.folder.errorString()));
    d.committed = true;
    return true;
}

} // namespace msts
