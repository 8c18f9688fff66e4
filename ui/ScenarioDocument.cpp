#include "ScenarioDocument.h"

#include <QUndoCommand>

#include <algorithm>
#include <type_traits>

namespace msts::ui {

// Every edit stores the scenario before and after: scenarios are small, and a snapshot makes
// undo exact whatever the edit touched.
class ScenarioEditCommand : public QUndoCommand {
public:
    ScenarioEditCommand(ScenarioDocument *document, Scenario before, Scenario after, const QString &text, int mergeKey,
                        int burst)
        : QUndoCommand(text)
        , m_document(document)
        , m_before(std::move(before))
        , m_after(std::move(after))
        , m_mergeKey(mergeKey)
        , m_burst(burst)
    {
    }

    void undo() override { m_document->apply(m_before); }
    void redo() override { m_document->apply(m_after); }
    int id() const override { return m_mergeKey == 0 ? -1 : m_mergeKey; }
    bool mergeWith(const QUndoCommand *other) override
    {
        const auto *next = static_cast<const ScenarioEditCommand *>(other);
        if (next->m_burst != m_burst || next->text() != text())
            return false;
        m_after = next->m_after;
        return true;
    }

private:
    ScenarioDocument *m_document;
    Scenario m_before;
    Scenario m_after;
    int m_mergeKey;
    int m_burst;
};

ScenarioDocument::ScenarioDocument(QObject *parent)
    : QObject(parent)
{
    connect(&m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

void ScenarioDocument::reset(const Scenario &scenario, const QString &filePath)
{
    m_undoStack.clear();
    m_scenario = scenario;
    m_selection.clear();
    m_filePath = filePath;
    m_undoStack.setClean();
    emit scenarioChanged();
    emit selectionChanged();
    emit filePathChanged();
    emit modifiedChanged(false);
}

void ScenarioDocument::setFilePath(const QString &filePath)
{
    m_filePath = filePath;
    m_undoStack.setClean();
    emit filePathChanged();
}

void ScenarioDocument::edit(const Scenario &edited, const QString &text, int mergeKey)
{
    m_undoStack.push(new ScenarioEditCommand(this, m_scenario, edited, text, mergeKey, m_burst));
}

void ScenarioDocument::apply(const Scenario &scenario)
{
    m_scenario = scenario;
    pruneSelection();
    emit scenarioChanged();
}

EntityRef ScenarioDocument::addEntity(EntityKind kind, const Vec2 &positionM)
{
    Scenario s = m_scenario;
    const std::string name = uniqueName(kind).toStdString();
    EntityRef ref{kind, 0};
    QString text;
    // Appends a default entity of the list's kind at the position, named.
    auto append = [&](auto &list, const QString &label) {
        typename std::decay_t<decltype(list)>::value_type entity;
        entity.name = name;
        entity.positionM = positionM;
        list.push_back(entity);
        ref.index = static_cast<int>(list.size()) - 1;
        text = label;
    };
    switch (kind) {
    case EntityKind::Transmitter:
        append(s.transmitters, tr("Add transmitter"));
        break;
    case EntityKind::Receiver:
        append(s.receivers, tr("Add UAV"));
        break;
    case EntityKind::Target:
        append(s.targets, tr("Add target"));
        break;
    }
    edit(s, text);
    setSelection({ref});
    return ref;
}

bool ScenarioDocument::removeEntities(const QList<EntityRef> &requested)
{
    // A copy, and the undo text made first: callers pass selection(), which is cleared below.
    const QList<EntityRef> entities = requested;
    if (entities.isEmpty())
        return false;
    const QString text = entities.size() == 1 ? tr("Delete %1").arg(nameOf(entities.front()))
                                              : tr("Delete %n items", "", int(entities.size()));
    Scenario s = m_scenario;
    auto removeFrom = [&entities](auto &list, EntityKind kind) {
        for (int i = static_cast<int>(list.size()) - 1; i >= 0; --i)
            if (entities.contains(EntityRef{kind, i}))
                list.erase(list.begin() + i);
    };
    removeFrom(s.transmitters, EntityKind::Transmitter);
    removeFrom(s.receivers, EntityKind::Receiver);
    removeFrom(s.targets, EntityKind::Target);
    if (s.transmitters.empty() || s.receivers.empty() || s.targets.empty())
        return false;
    m_selection.clear();
    edit(s, text);
    emit selectionChanged();
    return true;
}

void ScenarioDocument::moveEntities(const QList<EntityRef> &entities, const Vec2 &deltaM, int mergeKey)
{
    Scenario s = m_scenario;
    for (const EntityRef &e : entities) {
        switch (e.kind) {
        case EntityKind::Transmitter:
            s.transmitters[e.index].positionM += deltaM;
            break;
        case EntityKind::Receiver:
            s.receivers[e.index].positionM += deltaM;
            break;
        case EntityKind::Target:
            s.targets[e.index].positionM += deltaM;
            break;
        }
    }
    edit(s, entities.size() == 1 ? tr("Move %1").arg(nameOf(entities.front())) : tr("Move %n items", "", int(entities.size())),
         mergeKey);
}

void ScenarioDocument::setCourse(const EntityRef &entity, double headingDeg, double speedMps, int mergeKey)
{
    Scenario s = m_scenario;
    if (entity.kind == EntityKind::Receiver) {
        s.receivers[entity.index].headingDeg = headingDeg;
        s.receivers[entity.index].speedMps = speedMps;
    } else if (entity.kind == EntityKind::Target) {
        s.targets[entity.index].headingDeg = headingDeg;
        s.targets[entity.index].speedMps = speedMps;
    } else {
        return;
    }
    edit(s, tr("Set course of %1").arg(nameOf(entity)), mergeKey);
}

Vec2 ScenarioDocument::positionOf(const EntityRef &entity) const
{
    switch (entity.kind) {
    case EntityKind::Transmitter:
        return m_scenario.transmitters[entity.index].positionM;
    case EntityKind::Receiver:
        return m_scenario.receivers[entity.index].positionM;
    case EntityKind::Target:
        break;
    }
    return m_scenario.targets[entity.index].positionM;
}

QString ScenarioDocument::nameOf(const EntityRef &entity) const
{
    switch (entity.kind) {
    case EntityKind::Transmitter:
        return QString::fromStdString(m_scenario.transmitters[entity.index].name);
    case EntityKind::Receiver:
        return QString::fromStdString(m_scenario.receivers[entity.index].name);
    case EntityKind::Target:
        break;
    }
    return QString::fromStdString(m_scenario.targets[entity.index].name);
}

int ScenarioDocument::count(EntityKind kind) const
{
    switch (kind) {
    case EntityKind::Transmitter:
        return static_cast<int>(m_scenario.transmitters.size());
    case EntityKind::Receiver:
        return static_cast<int>(m_scenario.receivers.size());
    case EntityKind::Target:
        break;
    }
    return static_cast<int>(m_scenario.targets.size());
}

QString ScenarioDocument::uniqueName(EntityKind kind) const
{
    const QString stem = kind == EntityKind::Transmitter ? QStringLiteral("Tx %1")
        : kind == EntityKind::Receiver                   ? QStringLiteral("UAV %1")
                                                         : QStringLiteral("Target %1");
    auto taken = [this](const std::string &name) {
        auto in = [&name](const auto &list) {
            return std::any_of(list.begin(), list.end(), [&name](const auto &e) { return e.name == name; });
        };
        return in(m_scenario.transmitters) || in(m_scenario.receivers) || in(m_scenario.targets);
    };
    for (int n = count(kind) + 1;; ++n) {
        const std::string name = stem.arg(n).toStdString();
        if (!taken(name))
            return QString::fromStdString(name);
    }
}

void ScenarioDocument::setSelection(const QList<EntityRef> &selection)
{
    if (selection == m_selection)
        return;
    m_selection = selection;
    emit selectionChanged();
}

void ScenarioDocument::pruneSelection()
{
    QList<EntityRef> kept;
    for (const EntityRef &e : m_selection)
        if (e.index < count(e.kind))
            kept.push_back(e);
    if (kept != m_selection) {
        m_selection = kept;
        emit selectionChanged();
    }
}

} // namespace msts::ui
