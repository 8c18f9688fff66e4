#pragma once
// What the main window does with every chart of the run: give it the controller's history and
// the scenario (names, duration), refresh it on SimulationController::progressed(), export it.
// HeadingChart, SnrChart (one QChartView each) and ErrorChart (two stacked) implement it.
#include "RunHistory.h"
#include "model/Scenario.h"

#include <QSize>
#include <QString>

namespace msts::ui {

class RunChartView {
public:
    virtual ~RunChartView() = default;
    // Not owned; nullptr shows nothing. The history must outlive the chart or be unset first.
    virtual void setHistory(const RunHistory *history) = 0;
    // Legend names (UAVs, transmitters, targets) and the time axis (the scenario's duration).
    virtual void setScenario(const Scenario &scenario) = 0;
    // Brings the chart up to date with the history: cheap when only points were appended.
    virtual void refresh() = 0;
    // Renders at `size` pixels, the view left as it was; written atomically. False with `error`.
    virtual bool exportPng(const QString &path, QSize size, QString *error = nullptr) = 0;
    virtual bool exportSvg(const QString &path, QSize size, QString *error = nullptr) = 0;
};

} // namespace msts::ui
