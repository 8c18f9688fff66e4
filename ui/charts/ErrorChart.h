#pragma once
// The tracking error against time (the paper's Figs. 5, 8, 11): the position error norm
// |p_hat - p| (m) with the PCRLB beside it (dashed, MODEL.md sec. 9) above the velocity error
// norm |v_hat - v| (m/s), as two stacked charts sharing the time axis's range.
#include "HistoryChart.h"

#include <QWidget>

class QBoxLayout;

namespace msts::ui {

// One of the two: the position error (with the PCRLB) or the velocity error, per target.
class ErrorNormChart : public HistoryChart {
    Q_OBJECT

public:
    enum class Quantity { Position, Velocity };

    explicit ErrorNormChart(Quantity quantity, QWidget *parent = nullptr);

    Quantity quantity() const { return m_quantity; }
    // A logarithmic value axis; values <= 0 (the exact initial estimate) are drawn at its floor.
    void setLogScale(bool log);
    bool logScale() const { return isLogScale(); }
    // Line indices of target t's error and its PCRLB.
    int errorLine(int target) const;
    int boundLine(int target) const;

protected:
    void createLines(const RunHistory &history) override;
    void scanValues(const RunHistory &history, int from, int to, ValueExtent &extent) const override;
    void appendPoints(const RunHistory &history, int from, int to) override;
    ValueFit valueFit() const override { return ValueFit::FromZero; }

private:
    const std::vector<double> &values(const RunHistory &history, int target) const;
    // The PCRLB of the quantity (the position or the velocity bound).
    const std::vector<double> &bounds(const RunHistory &history, int target) const;

    Quantity m_quantity;
    int m_targets = 0;
};

// The two as one dock widget (stacked, or side by side in a wide dock) and one exported figure
// (position above velocity).
class ErrorChart : public QWidget, public RunChartView {
    Q_OBJECT

public:
    explicit ErrorChart(QWidget *parent = nullptr);

    ErrorNormChart *positionChart() const { return m_position; }
    ErrorNormChart *velocityChart() const { return m_velocity; }

    void setHistory(const RunHistory *history) override;
    void setScenario(const Scenario &scenario) override;
    void refresh() override;
    bool exportPng(const QString &path, QSize size, QString *error = nullptr) override;
    bool exportSvg(const QString &path, QSize size, QString *error = nullptr) override;

    // Both charts (connectable to a checkable action's toggled(bool)).
    void setLogScale(bool log);
    bool logScale() const { return m_position->logScale(); }

    // Paints both, laid out at `size` (position above velocity), for exports and composite figures.
    void renderTo(QPainter &painter, QSize size);

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    static constexpr double kSideBySideAspect = 1.6; // width / height above which the two sit side by side

    QBoxLayout *m_layout = nullptr;
    ErrorNormChart *m_position = nullptr;
    ErrorNormChart *m_velocity = nullptr;
};

} // namespace msts::ui
