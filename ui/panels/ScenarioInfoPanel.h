#pragma once
// The scenario's name and description.
#include <QList>
#include <QWidget>

class QLabel;

namespace msts::ui::panels {

class ScenarioBinder;

class ScenarioInfoPanel : public QWidget {
    Q_OBJECT

public:
    // Binds its fields through `binder`; their labels are appended to `alignedLabels`, for the
    // page to give every section one label width.
    ScenarioInfoPanel(ScenarioBinder *binder, QList<QLabel *> *alignedLabels, QWidget *parent = nullptr);
};

} // namespace msts::ui::panels
