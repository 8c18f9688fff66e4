#pragma once
// The tracking filter (EKF): where each target's estimate starts, the process noise Q it assumes,
// its initial covariance P0, and the divergence threshold that judges its runs.
#include <QList>
#include <QWidget>

class QLabel;

namespace msts::ui::panels {

class FormSection;
class ScenarioBinder;

class FilterPanel : public QWidget {
    Q_OBJECT

public:
    // Binds its fields through `binder`; their labels are appended to `alignedLabels`, for the
    // page to give every section one label width.
    FilterPanel(ScenarioBinder *binder, QList<QLabel *> *alignedLabels, QWidget *parent = nullptr);

private:
    void addInitialEstimate(FormSection &filter, ScenarioBinder *b); // the start and its explicit values
    void addNoiseAndCovariance(FormSection &filter, ScenarioBinder *b); // Q and P0
};

} // namespace msts::ui::panels
