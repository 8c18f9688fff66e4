#include "PaperFigures.h"

#include "TrajectoryFigure.h"
#include "charts/ChartExport.h"
#include "charts/ErrorChart.h"
#include "charts/HeadingChart.h"
#include "charts/RmseComparisonChart.h"

#include "model/QtStrings.h"
#include "model/WriteError.h"
#include "output/AtomicFolder.h"
#include "output/OutputKinds.h"
#include "scenario/ScenarioIo.h"
#include "sim/MonteCarlo.h"
#include "sim/Simulation.h"

#include <QChart>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>

#include <algorithm>
#include <exception>
#include <thread>

namespace msts::ui {
namespace {

const QString kMarkerFile = QStringLiteral("run.json");


bool cancelled(const PaperFiguresOptions &options) { return options.cancel && options.cancel->load(); }

// Paints a figure laid out at size / scale logical pixels over the whole of (0, 0, size) pixels.
FigurePainter scaled(double scale, std::function<void(QPainter &, QSize logical)> paintLogical)
{
    return [scale, paintLogical = std::move(paintLogical)](QPainter &painter, QSize size) {
        const QSize logical(std::max(1, qRound(size.width() / scale)), std::max(1, qRound(size.height() / scale)));
        painter.save();
        painter.scale(static_cast<double>(size.width()) / logical.width(),
                      static_cast<double>(size.height()) / logical.height());
        paintLogical(painter, logical);
        painter.restore();
    };
}

bool writeFigure(const QString &path, const PaperFiguresOptions &options, const FigurePainter &paint,
                 const QString &title, std::string &error)
{
    QString why;
    const bool ok = options.format == FigureFormat::Svg ? exportFigureSvg(path, options.size, paint, title, &why)
                                                        : exportFigurePng(path, options.size, paint, &why);
    if (!ok)
        error = why.toStdString();
    return ok;
}

// "mia (paper-2010, run 0)": what a single-run figure shows.
QString runCaption(const std::string &policy, const Scenario &scenario)
{
    return QStringLiteral("%1 (%2, run 0)").arg(qs(policy), qs(scenario.name));
}

// Run 0 of every policy as the app keeps it: step 0 here, steps 1..K from the study.
std::vector<RunHistory> startHistories(const Scenario &scenario, const std::vector<std::string> &policies)
{
    std::vector<RunHistory> histories(policies.size());
    for (std::size_t p = 0; p < policies.size(); ++p) {
        histories[p].reset(scenario);
        const Simulation simulation(scenario, 0, policies[p]);
        histories[p].append(simulation.initialRecord());
    }
    return histories;
}

QJsonObject runJson(const Scenario &scenario, const PaperFiguresOptions &options, const PaperFiguresOutcome &outcome,
                    const std::vector<std::string> &files)
{
    QJsonArray policies;
    for (const std::string &p : options.policies)
        policies.append(qs(p));
    QJsonArray written;
    for (const std::string &f : files)
        written.append(qs(f));
    QJsonObject run;
    run[QStringLiteral("format")] = QStringLiteral("msts-figures");
    run[QStringLiteral("version")] = 1;
    run[QStringLiteral("program")] = QStringLiteral("msts");
    run[QStringLiteral("program_version")] = QStringLiteral(MSTS_VERSION);
    run[QStringLiteral("seed")] = static_cast<qint64>(scenario.seed);
    run[QStringLiteral("runs")] = static_cast<qint64>(options.runs);
    run[QStringLiteral("steps")] = scenario.time.steps();
    run[QStringLiteral("policies")] = policies;
    run[QStringLiteral("threads")] = outcome.threads;
    run[QStringLiteral("figure_format")] = QLatin1String(figureSuffix(options.format));
    run[QStringLiteral("width_px")] = options.size.width();
    run[QStringLiteral("height_px")] = options.size.height();
    run[QStringLiteral("files")] = written;
    run[QStringLiteral("scenario")] = scenarioToJson(scenario);
    run[QStringLiteral("wall_time_s")] = outcome.studyWallTimeS;
    return run;
}

// Runs the study, run 0 of every policy kept whole in `histories` for the single-run figures, and
// puts its threads and time into `outcome`; false with outcome.error (and .cancelled) set when it
// throws, is interrupted or fails.
bool runStudy(const Scenario &scenario, const PaperFiguresOptions &options, std::vector<RunHistory> &histories,
              MonteCarloOutcome &study, PaperFiguresOutcome &outcome)
{
    try {
        histories = startHistories(scenario, options.policies);
        MonteCarloOptions mc;
        mc.policies = options.policies;
        mc.runs = options.runs;
        mc.threads = options.threads > 0 ? options.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
        mc.cancel = options.cancel;
        mc.progress = options.progress;
        // Run 0 of a policy is one worker's, step after step, and no other run touches its
        // history; the workers have finished when runMonteCarlo returns.
        mc.onStep = [&histories](int policy, std::int64_t run, const StepRecord &record) {
            if (run == 0)
                histories[static_cast<std::size_t>(policy)].append(record);
        };
        study = runMonteCarlo(scenario, mc);
    } catch (const std::exception &e) {
        outcome.error = e.what();
        return false;
    }
    outcome.threads = study.threads;
    outcome.studyWallTimeS = study.wallTimeS;
    if (study.cancelled || cancelled(options)) {
        outcome.cancelled = true;
        outcome.error = "interrupted";
        return false;
    }
    if (!study.ok) {
        outcome.error = study.error;
        return false;
    }
    return true;
}

// The three figures of one policy's run 0 (trajectories, headings, errors), each into the file
// `nextPath` gives; false with the reason at the first that cannot be written.
bool writeRunFigures(const Scenario &scenario, const PaperFiguresOptions &options, double scale,
                     const std::string &policy, const RunHistory &history, const std::function<QString()> &nextPath,
                     std::string &error)
{
    const QString caption = runCaption(policy, scenario);

    const QString mapTitle = QObject::tr("Trajectories: %1").arg(caption);
    const FigurePainter map = [&](QPainter &painter, QSize size) {
        paintTrajectoryFigure(painter, size, scale, scenario, history, mapTitle);
    };
    if (!writeFigure(nextPath(), options, map, mapTitle, error))
        return false;

    HeadingChart headings;
    headings.setScenario(scenario);
    headings.setHistory(&history);
    headings.chart()->setTitle(QObject::tr("UAV headings: %1").arg(caption));
    if (!writeFigure(
            nextPath(), options,
            scaled(scale, [&headings](QPainter &painter, QSize logical) { headings.renderTo(painter, logical); }),
            headings.chart()->title(), error))
        return false;

    ErrorChart errors;
    errors.setScenario(scenario);
    errors.setHistory(&history);
    errors.setLogScale(options.logErrors);
    errors.positionChart()->chart()->setTitle(QObject::tr("Position error: %1").arg(caption));
    return writeFigure(
        nextPath(), options,
        scaled(scale, [&errors](QPainter &painter, QSize logical) { errors.renderTo(painter, logical); }),
        QObject::tr("Tracking errors: %1").arg(caption), error);
}

// Every policy's position RMSE over the study, with the PCRLB, into the file `nextPath` gives.
bool writeComparisonFigure(const MonteCarloOutcome &study, const MonteCarloSummary &summary, const Scenario &scenario,
                           const PaperFiguresOptions &options, double scale, const std::function<QString()> &nextPath,
                           std::string &error)
{
    RmseComparisonChart comparison;
    comparison.setLogScale(options.logRmse);
    comparison.setStudy(study.data, summary, scenario, comparisonBoundPolicy(options.policies, scenario));
    return writeFigure(
        nextPath(), options,
        scaled(scale, [&comparison](QPainter &painter, QSize logical) { comparison.renderTo(painter, logical); }),
        comparison.chart()->title(), error);
}

// run.json (runJson()) into `path`; false with the reason.
bool writeRunJson(const Scenario &scenario, const PaperFiguresOptions &options, const PaperFiguresOutcome &outcome,
                  const std::vector<std::string> &files, const QString &path, std::string &error)
{
    const QByteArray json = QJsonDocument(runJson(scenario, options, outcome, files)).toJson(QJsonDocument::Indented);
    QString why;
    if (!writeWholeFile(path, json, why)) {
        error = why.toStdString();
        return false;
    }
    return true;
}

} // namespace

const char *figureSuffix(FigureFormat format) { return format == FigureFormat::Svg ? "svg" : "png"; }

double figureScale(QSize size) { return std::max(1.0, size.width() / kReportColumnPx); }

std::vector<std::string> paperFigureFiles(const std::vector<std::string> &policies, FigureFormat format)
{
    const std::string ext = std::string(".") + figureSuffix(format);
    std::vector<std::string> files;
    for (const std::string &p : policies)
        for (const char *figure : {"-trajectories", "-headings", "-error"})
            files.push_back(p + figure + ext);
    files.push_back("comparison-rmse" + ext);
    files.push_back(kMarkerFile.toStdString());
    return files;
}

bool checkPaperFiguresTarget(const std::string &dir, std::string &error)
{
    AtomicFolder folder(dir, figuresOutputKinds());
    if (folder.checkTarget())
        return true;
    error = folder.errorString();
    return false;
}

PaperFiguresOutcome writePaperFigures(const Scenario &scenario, const PaperFiguresOptions &options,
                                      const std::string &dir)
{
    QElapsedTimer clock;
    clock.start();
    PaperFiguresOutcome outcome;
    const auto fail = [&outcome](const std::string &message) {
        outcome.error = message;
        return outcome;
    };
    AtomicFolder folder(dir, figuresOutputKinds());
    if (!folder.checkTarget()) // before the study, not after it
        return fail(folder.errorString());
    if (options.policies.empty() || options.runs < 1)
        return fail("no policies or no runs to draw");

    // --- The study; run 0 of every policy kept whole for the single-run figures. ---
    std::vector<RunHistory> histories;
    MonteCarloOutcome study;
    if (!runStudy(scenario, options, histories, study, outcome))
        return outcome;
    const MonteCarloSummary summary = summarizeMonteCarlo(study.data);

    // --- The figures, into the temporary folder. ---
    if (!folder.create())
        return fail(folder.errorString());
    const double scale = figureScale(options.size);
    const std::vector<std::string> files = paperFigureFiles(options.policies, options.format);
    std::size_t next = 0;
    std::string error;
    const auto pathOf = [&](std::size_t index) { return folder.filePath(qs(files[index])); };
    const std::function<QString()> nextPath = [&] { return pathOf(next++); };
    for (std::size_t p = 0; p < options.policies.size(); ++p) {
        if (!writeRunFigures(scenario, options, scale, options.policies[p], histories[p], nextPath, error))
            return fail(error);
        if (cancelled(options)) {
            outcome.cancelled = true;
            return fail("interrupted");
        }
    }
    if (!writeComparisonFigure(study, summary, scenario, options, scale, nextPath, error))
        return fail(error);

    // --- run.json, the marker that lets a later run replace the folder; then publish. ---
    if (!writeRunJson(scenario, options, outcome, files, pathOf(next), error))
        return fail(error);
    if (cancelled(options)) {
        outcome.cancelled = true;
        folder.discard();
        return fail("interrupted");
    }
    if (!folder.commit())
        return fail(folder.errorString());
    outcome.ok = true;
    outcome.warning = folder.warning();
    outcome.targetPath = folder.target().toStdString();
    outcome.files = files;
    outcome.wallTimeS = clock.elapsed() / 1000.0;
    return outcome;
}

} // namespace msts::ui
