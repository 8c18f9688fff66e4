#pragma once
// The measurements and the radar environment: the measurement kind, noise on or off, the delay
// and Doppler accuracy floors and the receivers' noise temperature.
#include <QList>
#include <QWidget>

class QLabel;

namespace msts::ui::panels {

class ScenarioBinder;

class MeasurementPanel : public QWidget {
    Q_OBJECT

public:
    // Binds its fields through `binder`; their labels are appended to `alignedLabels`, for the
    // page to give every section one label width.
    MeasurementPanel(ScenarioBinder *binder, QList<QLabel *> *alignedLabels, QWidget *parent = nullptr);
};

} // namespace msts::ui::panels
