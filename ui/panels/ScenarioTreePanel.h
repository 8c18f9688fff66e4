#pragma once
// The scenario's entities as a tree: Transmitters, Receivers (UAVs), Targets and the Airspace (the
// no-fly zones, then the keep-in area), by name. The tree's selection is the document's selection (both ways,
// multi-selection allowed); Add and Delete (buttons, context menu, the Delete key) go through the document's undo
// stack.
#include "ScenarioDocument.h"

#include <QWidget>

#include <functional>

class QLabel;
class QToolButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace msts::ui {

class ScenarioTreePanel : public QWidget {
    Q_OBJECT

public:
    explicit ScenarioTreePanel(ScenarioDocument *document, QWidget *parent = nullptr);

    // Where Add places a new entity. By default: near the centroid of the scenario's entities,
    // clear of the existing ones. The main window may supply, say, the map view's centre.
    void setPlacement(std::function<Vec2(EntityKind)> placement) { m_placement = std::move(placement); }

    // Adds an entity of this kind (selected afterwards); deletes the selected entities (refused,
    // with a message in the panel, when a list would become empty).
    void addEntity(EntityKind kind);
    void deleteSelected();

signals:
    // Double-click or "Center on map": the main window centres the map on it.
    void entityActivated(const msts::ui::EntityRef &entity);

private:
    void rebuild();
    void rebuildAirspace();
    static EntityRef refOf(const QTreeWidgetItem *item);
    void syncSelectionFromDocument();
    void applyDocumentSelection();
    void selectionChangedInTree();
    void updateButtons();
    void showContextMenu(const QPoint &position);
    void showNote(const QString &text);
    Vec2 defaultPlacement(EntityKind kind) const;
    QTreeWidgetItem *groupItem(EntityKind kind) const;
    QTreeWidgetItem *entityItem(const EntityRef &entity) const;
    QString deletionProblem(const QList<EntityRef> &entities) const;

    ScenarioDocument *m_document;
    QTreeWidget *m_tree = nullptr;
    QToolButton *m_addButton = nullptr;
    QToolButton *m_deleteButton = nullptr;
    QLabel *m_note = nullptr;
    std::function<Vec2(EntityKind)> m_placement;
    bool m_syncing = false;
};

} // namespace msts::ui
