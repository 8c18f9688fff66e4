#pragma once
// Edits the selected transmitter, UAV receiver, target or zone: every field of FORMATS.md, with units
// and ranges. Each change is validated (validateScenario) on an edited copy of the scenario and
// becomes one undo step ("Set speed of UAV 1"); a refused value stays in its field, highlighted,
// with the reason under the form, and the document is unchanged. Changes from the document (undo,
// map drags) refresh the fields without emitting edits.
#include "ScenarioDocument.h"

#include <QWidget>

#include <optional>

class QLabel;
class QStackedWidget;

namespace msts::ui {

namespace panels {
class ScenarioBinder;
class ValidationMessage;
} // namespace panels

class PropertyEditor : public QWidget {
    Q_OBJECT

public:
    explicit PropertyEditor(ScenarioDocument *document, QWidget *parent = nullptr);

    // The entity shown for editing (one selected), if any.
    std::optional<EntityRef> entity() const { return m_entity; }

private:
    void refresh();
    Transmitter *transmitter(Scenario &s) const;
    Receiver *receiver(Scenario &s) const;
    Target *target(Scenario &s) const;
    Zone *zone(Scenario &s) const;

    ScenarioDocument *m_document;
    QLabel *m_title = nullptr;
    QStackedWidget *m_pages = nullptr;
    QLabel *m_hint = nullptr;
    QLabel *m_multi = nullptr;
    QWidget *m_transmitterPage = nullptr;
    QWidget *m_receiverPage = nullptr;
    QWidget *m_targetPage = nullptr;
    QWidget *m_zonePage = nullptr;
    panels::ValidationMessage *m_message = nullptr;
    panels::ScenarioBinder *m_transmitterBinder = nullptr;
    panels::ScenarioBinder *m_receiverBinder = nullptr;
    panels::ScenarioBinder *m_targetBinder = nullptr;
    panels::ScenarioBinder *m_zoneBinder = nullptr;
    std::optional<EntityRef> m_entity;
};

} // namespace msts::ui
