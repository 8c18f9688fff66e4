#pragma once
// The airspace's scenario-wide setting: the least distance between any two mobile UAVs. On the
// scenario settings page and on every zone's page (the zones are where one looks for it).
#include <QList>
#include <QWidget>

class QLabel;

namespace msts::ui::panels {

class ScenarioBinder;

class AirspacePanel : public QWidget {
    Q_OBJECT

public:
    // Binds its field through `binder`; its label is appended to `alignedLabels`.
    AirspacePanel(ScenarioBinder *binder, QList<QLabel *> *alignedLabels, QWidget *parent = nullptr);
};

} // namespace msts::ui::panels
