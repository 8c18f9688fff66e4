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

enum class EntityKind { Transmitter, Receiver, Target };

// One transmitter, receiver or target, by kind and index in its scenario list.
struct EntityRef {
    EntityKind kind = EntityKind::Receiver;
    int index = 0;
    friend bool operator==(const EntityRef &, const EntityRef &) = default;
};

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
    // Adds an entity with the paper's defaults at a position, with a fresh unique name; selects it.
    EntityRef addEntity(EntityKind kind, const Vec2 &positionM);
    // Removes the entities (refused, returning false, when a list would become empty: FORMATS.md
    // requires one of each).
    bool removeEntities(const QList<EntityRef> &entities);
    void moveEntities(const QList<EntityRef> &entities, const Vec2 &deltaM, int mergeKey = 0);
    // A receiver's heading and speed, or a target's course and speed.
    void setCourse(const EntityRef &entity, double headingDeg, double speedMps, int mergeKey = 0);

    // --- Queries ---
    Vec2 positionOf(const EntityRef &entity) const;
    QString nameOf(const EntityRef &entity) const;
    int count(EntityKind kind) const;
    QString uniqueName(EntityKind kind) const; // "UAV 3", "Tx 2", "Target 2"

    // --- Selection (not part of the undo history) ---
    const QList<EntityRef> &selection() const { return m_selection; }
    void setSelection(const QList<EntityRef> &selection);

    // Ends a burst of merged edits (mouse release, editing finished): the next edit with the same
    // merge key starts a new undo command.
    void finishEditBurst() { ++m_burst; }

    // Merge keys for edits that arrive in bursts.
    enum MergeKey { NoMerge = 0, MoveMerge = 1, CourseMerge = 2, PropertyMerge = 3 };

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
