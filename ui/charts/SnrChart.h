#pragma once
// The SNR of every bistatic channel (transmitter -> target -> UAV) against time, in dB. A channel
// excluded at a step (MODEL.md sec. 4) leaves a gap. Colour: the UAV's; line style: the
// transmitter's (solid, dashed, dotted, ...).
#include "HistoryChart.h"

namespace msts::ui {

class SnrChart : public HistoryChart {
    Q_OBJECT

public:
    explicit SnrChart(QWidget *parent = nullptr);

protected:
    void createLines(const RunHistory &history) override;
    void scanValues(const RunHistory &history, int from, int to, ValueExtent &extent) const override;
    void appendPoints(const RunHistory &history, int from, int to) override;
    ValueFit valueFit() const override { return ValueFit::Around; }
};

} // namespace msts::ui
