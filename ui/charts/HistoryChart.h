#pragma once
// A chart of a run as the app keeps it (RunHistory): refresh() after every
// SimulationController::progressed() appends only the points added since the last refresh, and
// draws everything again only when the history was reset, the scenario's names or duration
// changed, or an axis change requires it. When the history was only thinned (its generation
// changed with its stride) the chart keeps what it has drawn - the same core values, at a finer
// resolution - and goes on from the last time drawn: no full redraw in the middle of a long run.
#include "ChartView.h"
#include "RunChartView.h"
#include "RunHistory.h"
#include "model/Scenario.h"

#include <QStringList>

namespace msts::ui {

class HistoryChart : public ChartView, public RunChartView {
    Q_OBJECT

public:
    explicit HistoryChart(QWidget *parent = nullptr);

    // Not owned; nullptr shows nothing. The history must outlive the chart or be unset first.
    void setHistory(const RunHistory *history) override;
    const RunHistory *history() const { return m_history; }
    // The names in the legend (UAVs, transmitters, targets) and the time axis (the scenario's
    // duration). Call it with the scenario given to the controller.
    void setScenario(const Scenario &scenario) override;
    // Brings the chart up to date with the history: cheap when only points were appended.
    void refresh() override;
    bool exportPng(const QString &path, QSize size, QString *error = nullptr) override
    {
        return ChartView::exportPng(path, size, error);
    }
    bool exportSvg(const QString &path, QSize size, QString *error = nullptr) override
    {
        return ChartView::exportSvg(path, size, error);
    }

protected:
    // Creates the lines for the history's shape (receiverCount(), ...), with the names below.
    virtual void createLines(const RunHistory &history) = 0;
    // Widens `extent` by the values of kept points [from, to).
    virtual void scanValues(const RunHistory &history, int from, int to, ValueExtent &extent) const = 0;
    // Appends kept points [from, to) to the lines.
    virtual void appendPoints(const RunHistory &history, int from, int to) = 0;
    // Before the points are appended again from the first.
    virtual void restartAppending() {}
    virtual ValueFit valueFit() const = 0;
    // The next refresh() draws everything again (after a change of the value axis).
    void invalidate() { m_stale = true; }

    QString receiverName(int i) const;
    QString transmitterName(int j) const;
    QString targetName(int t) const;

private:
    struct Shape {
        int receivers = -1, targets = -1, transmitters = -1, channels = -1;
        friend bool operator==(const Shape &, const Shape &) = default;
    };

    const RunHistory *m_history = nullptr;
    QStringList m_receiverNames;
    QStringList m_transmitterNames;
    QStringList m_targetNames;
    double m_durationS = 0.0;
    Shape m_shape;
    int m_generation = -1;
    int m_stride = 1;
    int m_done = 0;          // kept points appended so far
    double m_lastTimeS = 0.0; // the time of the last one
    bool m_stale = true;
    bool m_linesStale = true;
    ValueExtent m_extent;
};

} // namespace msts::ui
