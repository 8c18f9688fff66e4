#pragma once
// `msts figures`: the paper's figures for each policy, drawn by the app's own map and chart code
// into a folder. For every policy, from run 0 of the study (Simulation(scenario, 0, policy)):
//   <policy>-trajectories.<ext>  UAV and target tracks, a dot every 300 s, crosses at the starts
//                                (TrajectoryFigure; the paper's Figs. 3, 6, 9)
//   <policy>-headings.<ext>      UAV headings against time (HeadingChart; Figs. 4, 7, 10)
//   <policy>-error.<ext>         position error norm with the PCRLB above the velocity error norm
//                                (ErrorChart; Figs. 5, 8, 11, 13, 14)
// and, over the N paired runs of every policy (runMonteCarlo, summarizeMonteCarlo):
//   comparison-rmse.<ext>        every policy's position RMSE per step with the PCRLB
//                                (RmseComparisonChart)
//   run.json                     what was drawn: format "msts-figures", the scenario as resolved,
//                                seed, runs, policies, threads, size, files, program version
// The folder is published atomically (AtomicFolder: written beside the target, renamed into
// place; nothing is left behind on failure or cancellation) and replaces only an empty folder or
// provably an earlier figures folder (run.json of format "msts-figures", version 1, and only the
// files above for registered policies, png or svg).
//
// Text, symbols and line widths are laid out for a figure of size / scale logical pixels (about
// a report column at 96 dpi) and drawn at `scale`, so they stay readable when the image is shrunk
// to the page. Needs a QApplication (the map view is a widget); runs on its thread.
#include "model/Scenario.h"

#include <QSize>
#include <QString>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace msts::ui {

enum class FigureFormat { Png, Svg };

struct PaperFiguresOptions {
    std::vector<std::string> policies; // registered names, no repeats
    std::int64_t runs = 100;           // of the comparison chart's study, >= 1
    int threads = 0;                   // 0: std::thread::hardware_concurrency()
    FigureFormat format = FigureFormat::Png;
    QSize size{1200, 900}; // pixels (PNG) or CSS pixels (the SVG's width and height)
    bool logErrors = false; // logarithmic value axes on the error figures
    bool logRmse = true;    // ... and on the comparison (policies' RMSEs differ by decades)
    // Set from any thread (a signal handler) to stop within a step; nothing is written then.
    const std::atomic<bool> *cancel = nullptr;
    // The study's progress, on the calling thread, about ten times a second.
    std::function<void(std::int64_t runsDone, std::int64_t runsTotal)> progress;
};

struct PaperFiguresOutcome {
    bool ok = false;
    bool cancelled = false;
    std::string error;             // names the file or folder when !ok
    std::string warning;           // when ok: what could not be cleaned up (AtomicFolder::warning())
    std::string targetPath;        // absolute
    std::vector<std::string> files; // written, in order (run.json last)
    int threads = 0;               // of the study
    double studyWallTimeS = 0.0;
    double wallTimeS = 0.0;        // study and drawing
};

// "png", "svg".
const char *figureSuffix(FigureFormat format);
// The figure scale for a size: the width over kReportColumnPx, at least 1.
double figureScale(QSize size);
inline constexpr double kReportColumnPx = 640.0; // about 17 cm at 96 dpi

// The files writePaperFigures() writes, in order.
std::vector<std::string> paperFigureFiles(const std::vector<std::string> &policies, FigureFormat format);

// True when `dir` may be written (absent, empty, or provably an earlier figures folder); else false
// with a message naming what is in the way.
bool checkPaperFiguresTarget(const std::string &dir, std::string &error);

// Runs the study and writes the figures into `dir`. The scenario must be valid (resolved).
PaperFiguresOutcome writePaperFigures(const Scenario &scenario, const PaperFiguresOptions &options,
                                      const std::string &dir);

} // namespace msts::ui
