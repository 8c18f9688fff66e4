#pragma once
// The scenario-wide settings: the heading policy and its parameters (only those that apply to
// the chosen policy are enabled), time, measurements, the radar environment, the filter, the
// airspace's least separation, the divergence threshold, and the scenario's name and description.
// Same validation and undo rules as the property editor: every change is validated first and is
// one undo step ("Set policy").
#include "ScenarioDocument.h"

#include <QWidget>

namespace msts::ui {

namespace panels {
class ScenarioBinder;
class ValidationMessage;
} // namespace panels

class PolicyPanel : public QWidget {
    Q_OBJECT

public:
    explicit PolicyPanel(ScenarioDocument *document, QWidget *parent = nullptr);

private:
    void refresh();

    ScenarioDocument *m_document;
    panels::ValidationMessage *m_message = nullptr;
    panels::ScenarioBinder *m_binder = nullptr;
};

} // namespace msts::ui
