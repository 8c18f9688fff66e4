#pragma once
// Heading of each UAV against time (the paper's Figs. 4, 7, 10), -180..180 deg counter-clockwise
// from east. A heading that wraps at +-180 deg is drawn to the edge of the chart and continued
// from the opposite edge, never as a stroke across the chart.
#include "HistoryChart.h"

#include <vector>

namespace msts::ui {

class HeadingChart : public HistoryChart {
    Q_OBJECT

public:
    explicit HeadingChart(QWidget *parent = nullptr);

protected:
    void createLines(const RunHistory &history) override;
    void scanValues(const RunHistory &, int, int, ValueExtent &) const override {}
    void appendPoints(const RunHistory &history, int from, int to) override;
    void restartAppending() override;
    ValueFit valueFit() const override { return ValueFit::Fixed; }

private:
    struct Previous {
        double timeS = 0.0;
        double headingDeg = 0.0;
        bool valid = false;
    };
    std::vector<Previous> m_previous; // per receiver: the last point appended
};

} // namespace msts::ui
