#pragma once
// The scenario being edited in the app: one Scenario, one QUndoStack through which every edit
// passes (from the map or from a panel), the selection, and the file it came from. Views observe
// it; nothing else holds a second copy of the scenario.
#include "model/Scenario.h"

#include <QList>
#include <QObject>
#include <QString>
#include <QUndoStack>

namespace msts::ui {

// The platforms, and the airspace's zones (a no-fly zone by its index in airspace.noFly; the
// keep-in area, of which there is at most one, as index 0).
enum class EntityKind { Transmitter, Receiver, Target, NoFlyZone, KeepIn };

inline bool isZone(EntityKind kind) { return kind == EntityKind::NoFlyZone || kind == EntityKind::KeepIn; }

// One transmitter, receiver, target or zone, by kind and index in its scenario list.
struct EntityRef {
    EntityKind kind = EntityKind::Receiver;
    int index = 0;
    friend bool operator==(const EntityRef &, const EntityRef &) = default;
};

// Where a zone is said to be (its tree entry, "centre on map"): a circle's centre, a polygon's
// area centroid (the mean of its vertices when it has no area).
Vec2 zoneCentre(const Zone &zone);

// A zone moved by deltaM: its centre, or every vertex.
void translateZone(Zone &zone, const Vec2 &deltaM);

class ScenarioDocument : public QObject {
    Q_OBJECT

public:
    explicit ScenarioDocument(QObject *parent = nullptr);

    const Scenario &scenario() const { return m_scenario; }
    QUndoStack *undoStack() { return &m_undoStack; }

    // Replaces the whole document (New, Open): clears the undo history, marks it clean.
    void reset(const Scenario &scenario, const QString &filePath = {});
    const QString &filePath() const { return m_filePath; }
    void setFilePath(const QString &filePath); // after Save As; marks clean
    bool isModified() const { return !m_undoStack.isClean(); }

    // --- Edits: each is one undoable command. ---
    // The general edit: `edited` is the whole scenario after the change (panels build it from
    // scenario()). mergeKey != 0 merges consecutive edits with the same key into one command
    // (a drag, typing in a spin box).
    void edit(const Scenario &edited, const QString &text, int mergeKey = 0);
    // Adds an entity with the paper's defaults at a position (a zone: a 5 km circle around it), with
    // a fresh unique name; selects it.
    EntityRef addEntity(EntityKind kind, const Vec2 &positionM);
    // Removes the entities (refused, returning false, when a platform list would become empty:
    // FORMATS.md requires one of each; zones may all go).
    bool removeEntities(const QList<EntityRef> &entities);
    // Platforms move their start; zones move whole (centre or every vertex).
    void moveEntities(const QList<EntityRef> &entities, const Vec2 &deltaM, int mergeKey = 0);
    // What moveEntities pushes, for a caller that validates it first (the map).
    Scenario withMoved(const QList<EntityRef> &entities, const Vec2 &deltaM) const;
    QString moveText(const QList<EntityRef> &entities) const; // "Move UAV 1", "Move 3 items"
    // The scenario with `shape` added as a no-fly zone, or as the keep-in area (replacing the one
    // there, whose name it then takes), named afresh otherwise; `added` receives its reference.
    // Not pushed: the map validates it first, then edit()s it with zoneAdditionText().
    Scenario withZoneAdded(EntityKind kind, const Zone &shape, EntityRef *added) const;
    QString zoneAdditionText(EntityKind kind) const; // "Add no-fly zone", "Replace keep-in area"
    // A receiver's heading and speed, or a target's course and speed.
    void setCourse(const EntityRef &entity, double headingDeg, double speedMps, int mergeKey = 0);

    // --- Queries ---
    Vec2 positionOf(const EntityRef &entity) const;
    QString nameOf(const EntityRef &entity) const;
    int count(EntityKind kind) const;
    QString uniqueName(EntityKind kind) const; // "UAV 3", "Tx 2", "Target 2", "No-fly 1", "Keep-in"
    // The zone of a NoFlyZone or KeepIn reference (nullptr for a platform or out of range).
    const Zone *zoneOf(const EntityRef &entity) const;

    // --- Selection (not part of the undo history) ---
    const QList<EntityRef> &selection() const { return m_selection; }
    void setSelection(const QList<EntityRef> &selection);

    // Ends a burst of merged edits (mouse release, editing finished): the next edit with the same
    // merge key starts a new undo command.
    void finishEditBurst() { ++m_burst; }

    // Merge keys for edits that arrive in bursts.
    enum MergeKey { NoMerge = 0, MoveMerge = 1, CourseMerge = 2, PropertyMerge = 3, ZoneShapeMerge = 4 };

signals:
    // After any change of the scenario: an edit, an undo or redo, a reset.
    void scenarioChanged();
    void selectionChanged();
    void filePathChanged();
    void modifiedChanged(bool modified);

private:
    friend class ScenarioEditCommand;
    void apply(const Scenario &scenario); // used by the undo command
    void pruneSelection();

    Scenario m_scenario;
    QUndoStack m_undoStack;
    QList<EntityRef> m_selection;
    QString m_filePath;
    int m_burst = 0;
};

} // namespace msts::ui
