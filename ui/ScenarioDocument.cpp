#include "ScenarioDocument.h"

#include <QUndoCommand>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace msts::ui {

Vec2 zoneCentre(const Zone &zone)
{
    if (zone.circle)
        return zone.circle->centreM;
    const std::vector<Vec2> &v = zone.polygonM;
    if (v.empty())
        return Vec2::Zero();
    // The shoelace centroid, about the first vertex to keep far-away polygons exact.
    const Vec2 o = v.front();
    double twiceArea = 0.0;
    Vec2 sum = Vec2::Zero();
    Vec2 mean = Vec2::Zero();
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec2 a = v[i] - o;
        const Vec2 b = v[(i + 1) % v.size()] - o;
        const double cross = a.x() * b.y() - b.x() * a.y();
        twiceArea += cross;
        sum += (a + b) * cross;
        mean += a;
    }
    if (std::abs(twiceArea) < 1e-9 * std::max(1.0, mean.squaredNorm()))
        return o + mean / static_cast<double>(v.size());
    return o + sum / (3.0 * twiceArea);
}

void translateZone(Zone &zone, const Vec2 &deltaM)
{
    if (zone.circle)
        zone.circle->centreM += deltaM;
    else
        for (Vec2 &p : zone.polygonM)
            p += deltaM;
}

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
    case EntityKind::NoFlyZone:
    case EntityKind::KeepIn: {
        Zone zone;
        zone.circle = ZoneCircle{positionM, 5000.0};
        s = withZoneAdded(kind, zone, &ref);
        text = zoneAdditionText(kind);
        break;
    }
    }
    edit(s, text);
    setSelection({ref});
    return ref;
}

Scenario ScenarioDocument::withZoneAdded(EntityKind kind, const Zone &shape, EntityRef *added) const
{
    Scenario s = m_scenario;
    Zone zone = shape;
    if (kind == EntityKind::KeepIn) {
        zone.name = s.airspace.keepIn ? s.airspace.keepIn->name : uniqueName(kind).toStdString();
        s.airspace.keepIn = zone;
        if (added)
            *added = {EntityKind::KeepIn, 0};
    } else {
        zone.name = uniqueName(EntityKind::NoFlyZone).toStdString();
        s.airspace.noFly.push_back(zone);
        if (added)
            *added = {EntityKind::NoFlyZone, static_cast<int>(s.airspace.noFly.size()) - 1};
    }
    return s;
}

QString ScenarioDocument::zoneAdditionText(EntityKind kind) const
{
    if (kind != EntityKind::KeepIn)
        return tr("Add no-fly zone");
    return m_scenario.airspace.keepIn ? tr("Replace keep-in area") : tr("Add keep-in area");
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
    removeFrom(s.airspace.noFly, EntityKind::NoFlyZone);
    if (entities.contains(EntityRef{EntityKind::KeepIn, 0}))
        s.airspace.keepIn.reset();
    if (s.transmitters.empty() || s.receivers.empty() || s.targets.empty())
        return false;
    m_selection.clear();
    edit(s, text);
    emit selectionChanged();
    return true;
}

void ScenarioDocument::moveEntities(const QList<EntityRef> &entities, const Vec2 &deltaM, int mergeKey)
{
    edit(withMoved(entities, deltaM), moveText(entities), mergeKey);
}

Scenario ScenarioDocument::withMoved(const QList<EntityRef> &entities, const Vec2 &deltaM) const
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
        case EntityKind::NoFlyZone:
            translateZone(s.airspace.noFly[e.index], deltaM);
            break;
        case EntityKind::KeepIn:
            translateZone(*s.airspace.keepIn, deltaM);
            break;
        }
    }
    return s;
}

QString ScenarioDocument::moveText(const QList<EntityRef> &entities) const
{
    if (entities.isEmpty())
        return tr("Move");
    return entities.size() == 1 ? tr("Move %1").arg(nameOf(entities.front()))
                                : tr("Move %n items", "", int(entities.size()));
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
    case EntityKind::NoFlyZone:
    case EntityKind::KeepIn:
        return zoneCentre(*zoneOf(entity));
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
    case EntityKind::NoFlyZone:
    case EntityKind::KeepIn:
        return QString::fromStdString(zoneOf(entity)->name);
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
    case EntityKind::NoFlyZone:
        return static_cast<int>(m_scenario.airspace.noFly.size());
    case EntityKind::KeepIn:
        return m_scenario.airspace.keepIn ? 1 : 0;
    case EntityKind::Target:
        break;
    }
    return static_cast<int>(m_scenario.targets.size());
}

const Zone *ScenarioDocument::zoneOf(const EntityRef &entity) const
{
    if (entity.kind == EntityKind::NoFlyZone && entity.index >= 0 && entity.index < count(entity.kind))
        return &m_scenario.airspace.noFly[static_cast<std::size_t>(entity.index)];
    if (entity.kind == EntityKind::KeepIn && entity.index == 0 && m_scenario.airspace.keepIn)
        return &*m_scenario.airspace.keepIn;
    return nullptr;
}

QString ScenarioDocument::uniqueName(EntityKind kind) const
{
    QString stem;
    switch (kind) {
    case EntityKind::Transmitter:
        stem = QStringLiteral("Tx %1");
        break;
    case EntityKind::Receiver:
        stem = QStringLiteral("UAV %1");
        break;
    case EntityKind::Target:
        stem = QStringLiteral("Target %1");
        break;
    case EntityKind::NoFlyZone:
        stem = QStringLiteral("No-fly %1");
        break;
    case EntityKind::KeepIn:
        stem = QStringLiteral("Keep-in %1");
        break;
    }
    auto taken = [this](const std::string &name) {
        auto in = [&name](const auto &list) {
            return std::any_of(list.begin(), list.end(), [&name](const auto &e) { return e.name == name; });
        };
        const std::optional<Zone> &keepIn = m_scenario.airspace.keepIn;
        return in(m_scenario.transmitters) || in(m_scenario.receivers) || in(m_scenario.targets) ||
               in(m_scenario.airspace.noFly) || (keepIn && keepIn->name == name);
    };
    // There is one keep-in area: plainly "Keep-in" (numbered only if a no-fly zone has that name).
    if (kind == EntityKind::KeepIn && !taken("Keep-in"))
        return QStringLiteral("Keep-in");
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
