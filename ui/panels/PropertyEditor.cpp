#include "PropertyEditor.h"

#include "EntityPages.h"
#include "PanelSupport.h"

#include <QLabel>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace msts::ui {

namespace {

QString kindName(EntityKind kind)
{
    switch (kind) {
    case EntityKind::Transmitter:
        return PropertyEditor::tr("Transmitter");
    case EntityKind::Receiver:
        return PropertyEditor::tr("UAV receiver");
    case EntityKind::NoFlyZone:
        return PropertyEditor::tr("No-fly zone");
    case EntityKind::KeepIn:
        return PropertyEditor::tr("Keep-in area");
    case EntityKind::Target:
        break;
    }
    return PropertyEditor::tr("Target");
}

} // namespace

PropertyEditor::PropertyEditor(ScenarioDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->setSpacing(6);

    m_title = new QLabel;
    m_title->setObjectName(QStringLiteral("propertyTitle"));
    m_title->setTextFormat(Qt::RichText);
    m_title->setWordWrap(true);
    layout->addWidget(m_title);

    m_message = new panels::ValidationMessage;
    m_transmitterBinder = new panels::ScenarioBinder(document, m_message, this);
    m_receiverBinder = new panels::ScenarioBinder(document, m_message, this);
    m_targetBinder = new panels::ScenarioBinder(document, m_message, this);
    m_zoneBinder = new panels::ScenarioBinder(document, m_message, this);
    for (panels::ScenarioBinder *b : {m_transmitterBinder, m_receiverBinder, m_targetBinder, m_zoneBinder})
        b->setSubject([this] { return m_entity ? m_document->nameOf(*m_entity) : QString(); });

    m_pages = new QStackedWidget;
    m_hint = new QLabel(tr("Nothing selected.\n\nSelect a transmitter, a UAV, a target or a zone in the "
                           "Scenario tree or on the map to edit its properties."));
    m_hint->setObjectName(QStringLiteral("propertyHint"));
    m_multi = new QLabel;
    m_multi->setObjectName(QStringLiteral("propertyMulti"));
    for (QLabel *l : {m_hint, m_multi}) {
        l->setWordWrap(true);
        l->setAlignment(Qt::AlignHCenter | Qt::AlignTop);
        l->setMargin(12);
        l->setForegroundRole(QPalette::PlaceholderText);
        m_pages->addWidget(l);
    }
    m_transmitterPage = panels::buildTransmitterPage(m_transmitterBinder, [this](Scenario &s) { return transmitter(s); });
    m_receiverPage = panels::buildReceiverPage(m_receiverBinder, [this](Scenario &s) { return receiver(s); });
    m_targetPage = panels::buildTargetPage(m_targetBinder, [this](Scenario &s) { return target(s); });
    m_pages->addWidget(m_transmitterPage);
    m_pages->addWidget(m_receiverPage);
    m_zonePage = panels::buildZonePage(m_zoneBinder, [this](Scenario &s) { return zone(s); });
    m_pages->addWidget(m_targetPage);
    m_pages->addWidget(m_zonePage);
    layout->addWidget(m_pages, 1);
    layout->addWidget(m_message);

    connect(m_document, &ScenarioDocument::scenarioChanged, this, &PropertyEditor::refresh);
    connect(m_document, &ScenarioDocument::selectionChanged, this, &PropertyEditor::refresh);
    refresh();
}

Transmitter *PropertyEditor::transmitter(Scenario &s) const
{
    if (!m_entity || m_entity->kind != EntityKind::Transmitter || m_entity->index >= int(s.transmitters.size()))
        return nullptr;
    return &s.transmitters[m_entity->index];
}

Receiver *PropertyEditor::receiver(Scenario &s) const
{
    if (!m_entity || m_entity->kind != EntityKind::Receiver || m_entity->index >= int(s.receivers.size()))
        return nullptr;
    return &s.receivers[m_entity->index];
}

Target *PropertyEditor::target(Scenario &s) const
{
    if (!m_entity || m_entity->kind != EntityKind::Target || m_entity->index >= int(s.targets.size()))
        return nullptr;
    return &s.targets[m_entity->index];
}

Zone *PropertyEditor::zone(Scenario &s) const
{
    if (!m_entity)
        return nullptr;
    if (m_entity->kind == EntityKind::NoFlyZone && m_entity->index < int(s.airspace.noFly.size()))
        return &s.airspace.noFly[static_cast<std::size_t>(m_entity->index)];
    if (m_entity->kind == EntityKind::KeepIn && s.airspace.keepIn)
        return &*s.airspace.keepIn;
    return nullptr;
}

void PropertyEditor::refresh()
{
    const QList<EntityRef> &selection = m_document->selection();
    std::optional<EntityRef> shown;
    if (selection.size() == 1 && selection.front().index < m_document->count(selection.front().kind))
        shown = selection.front();
    const bool subjectChanged = shown != m_entity;
    m_entity = shown;

    if (!shown) {
        m_message->dismiss();
        m_title->setVisible(!selection.isEmpty()); // the dock's title says "Properties" already
        if (selection.isEmpty()) {
            m_pages->setCurrentWidget(m_hint);
            return;
        }
        int counts[5] = {0, 0, 0, 0, 0}; // by EntityKind
        QStringList names;
        for (const EntityRef &e : selection) {
            ++counts[static_cast<int>(e.kind)];
            if (e.index < m_document->count(e.kind))
                names << m_document->nameOf(e);
        }
        auto counted = [](int n, const QString &one, const QString &many) { return n == 1 ? one : many.arg(n); };
        QStringList parts;
        if (const int n = counts[static_cast<int>(EntityKind::Transmitter)])
            parts << counted(n, tr("1 transmitter"), tr("%1 transmitters"));
        if (const int n = counts[static_cast<int>(EntityKind::Receiver)])
            parts << counted(n, tr("1 UAV receiver"), tr("%1 UAV receivers"));
        if (const int n = counts[static_cast<int>(EntityKind::Target)])
            parts << counted(n, tr("1 target"), tr("%1 targets"));
        if (const int n = counts[static_cast<int>(EntityKind::NoFlyZone)])
            parts << counted(n, tr("1 no-fly zone"), tr("%1 no-fly zones"));
        if (counts[static_cast<int>(EntityKind::KeepIn)])
            parts << tr("the keep-in area");
        m_title->setText(tr("<b>%1 items selected</b>").arg(selection.size()));
        m_multi->setText(tr("%1: %2.\n\nSelect a single item to edit its properties. On the map, the "
                            "selected items can be moved together.")
                             .arg(parts.join(tr(", ")), names.join(tr(", "))));
        m_pages->setCurrentWidget(m_multi);
        return;
    }

    m_title->show();
    m_title->setText(tr("<b>%1</b> &nbsp;<span style=\"color:#6b7280\">%2</span>")
                         .arg(m_document->nameOf(*shown).toHtmlEscaped(), kindName(shown->kind)));
    switch (shown->kind) {
    case EntityKind::Transmitter:
        m_pages->setCurrentWidget(m_transmitterPage);
        m_transmitterBinder->refresh(subjectChanged);
        break;
    case EntityKind::Receiver:
        m_pages->setCurrentWidget(m_receiverPage);
        m_receiverBinder->refresh(subjectChanged);
        break;
    case EntityKind::Target:
        m_pages->setCurrentWidget(m_targetPage);
        m_targetBinder->refresh(subjectChanged);
        break;
    case EntityKind::NoFlyZone:
    case EntityKind::KeepIn:
        m_pages->setCurrentWidget(m_zonePage);
        m_zoneBinder->refresh(subjectChanged);
        break;
    }
}

} // namespace msts::ui
