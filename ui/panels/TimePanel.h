#pragma once
// The run's time: the time step, the duration, the steps they make, and the random seed.
#include <QList>
#include <QWidget>

class QLabel;

namespace msts::ui::panels {

class ScenarioBinder;

class TimePanel : public QWidget {
    Q_OBJECT

public:
    // Binds its fields through `binder`; their labels are appended to `alignedLabels`, for the
    // page to give every section one label width.
    TimePanel(ScenarioBinder *binder, QList<QLabel *> *alignedLabels, QWidget *parent = nullptr);
};

} // namespace msts::ui::panels
