#include "PolicyPanel.h"

#include "AirspacePanel.h"
#include "FilterPanel.h"
#include "HeadingPolicyPanel.h"
#include "MeasurementPanel.h"
#include "PanelSupport.h"
#include "ScenarioInfoPanel.h"
#include "TimePanel.h"

#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

namespace msts::ui {

PolicyPanel::PolicyPanel(ScenarioDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(6, 6, 6, 6);
    outer->setSpacing(6);
    m_message = new panels::ValidationMessage;
    m_binder = new panels::ScenarioBinder(document, m_message, this);

    // One page of sections, one binder and one message for all: the labels line up across the
    // sections, and a refused edit is explained under the page whichever section it came from.
    auto *content = new QWidget;
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(0, 0, 4, 0);
    layout->setSpacing(8);
    QList<QLabel *> labels;
    layout->addWidget(new panels::HeadingPolicyPanel(m_binder, &labels));
    layout->addWidget(new panels::TimePanel(m_binder, &labels));
    layout->addWidget(new panels::MeasurementPanel(m_binder, &labels));
    layout->addWidget(new panels::FilterPanel(m_binder, &labels));
    layout->addWidget(new panels::AirspacePanel(m_binder, &labels));
    layout->addWidget(new panels::ScenarioInfoPanel(m_binder, &labels));
    layout->addStretch(1);
    panels::alignLabelColumns(labels);

    outer->addWidget(panels::makeScrollPage(content), 1);
    outer->addWidget(m_message);

    connect(m_document, &ScenarioDocument::scenarioChanged, this, &PolicyPanel::refresh);
    refresh();
}

void PolicyPanel::refresh()
{
    m_binder->refresh();
}

} // namespace msts::ui
