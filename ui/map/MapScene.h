#pragma once
// The map canvas's scene: one item per transmitter, UAV, target and zone of the ScenarioDocument,
// the run overlays (TrackOverlay) while a run is shown, and the edit mode. It owns no scenario data:
// every edit goes through the document (and so its undo stack), and the items follow the
// document's scenarioChanged. Selection is synced both ways with document->selection().
// Scene units are metres, scene y = -north (MapCoordinates.h).
#include "ScenarioDocument.h"
#include "map/PlatformEditor.h"
#include "map/ZoneEditor.h"

#include <QGraphicsScene>
#include <QList>
#include <QPointer>

#include <memory>
#include <optional>
#include <vector>

class QMenu;

namespace msts::ui {

class RunHistory;

namespace map {
class PlannedPaths;
class HorizonPlans;
class PlatformItem;
class AirspaceItems;
struct DrawStep;
class TrackOverlay;
class ZoneDrawing;
class ZoneItem;
} // namespace map

class MapScene : public QGraphicsScene, public map::PlatformEditor, public map::ZoneEditor {
    Q_OBJECT

public:
    // The draw tools make zones: a circle is pressed at its centre and dragged to its radius; a
    // polygon's vertices are clicked, and a double-click or Enter closes it (Esc cancels). A
    // second keep-in area replaces the first (one undoable edit, and the status bar says so).
    enum class Tool {
        Select,
        PlaceTransmitter,
        PlaceReceiver,
        PlaceTarget,
        DrawNoFlyCircle,
        DrawNoFlyPolygon,
        DrawKeepInCircle,
        DrawKeepInPolygon
    };
    Q_ENUM(Tool)

    explicit MapScene(ScenarioDocument *document, QObject *parent = nullptr);
    ~MapScene() override;

    ScenarioDocument *document() const { return m_document; }

    // The scene point of an East-North position and back (MapCoordinates.h: scene y = -north).
    static QPointF scenePointFor(const Vec2 &eastNorthM);
    static Vec2 eastNorthFor(const QPointF &scenePoint);

    // A click in a place tool adds the entity there and returns to Select (Shift+click keeps the
    // tool, to place several; so does Shift on a zone's last click or release). Another tool
    // cancels a zone being drawn.
    void setTool(Tool tool);
    Tool tool() const { return m_tool; }

    // --- Drawing zones (the draw tools) ---
    bool isDrawingZone() const;
    // Enter: closes the polygon being drawn (said in the status bar with fewer than 3 vertices).
    void closeZoneDraft();
    // Backspace: forgets the polygon's last vertex; false when there was none.
    bool removeLastDraftVertex();
    const map::ZoneDrawing &zoneDrawing() const { return *m_drawing; }

    // The view's zoom, for the zones' outlines (they take clicks a few pixels either side).
    void setMetresPerPixel(double metresPerPixel);

    // nullptr: no run overlays. The history is not owned; it must outlive its use here.
    void setRunHistory(const RunHistory *history);
    const RunHistory *runHistory() const { return m_history; }
    // New data in the history: update the overlays incrementally (cheap; call at <= 60 Hz).
    void refreshRun();
    // A run is on the map: the history has gone past step 0 (step 0 alone is the scenario as
    // edited). Platforms then show at their latest positions and cannot be dragged (they are not
    // where the scenario has them); other edits work, and the main window resets the run on any
    // edit. The scenario shows again when the history is reset or removed.
    bool isShowingRun() const;
    bool isEditable() const { return !isShowingRun(); } // platforms and handles can be dragged

    // The receding-horizon plans of the step shown (MODEL.md 7.7), drawn while `show` (the main
    // window: while the run is paused).
    void setShowHorizonPlans(bool show);
    const map::HorizonPlans &horizonPlans() const { return *m_horizonPlans; }

    void setCovarianceSigma(double sigma); // ellipse size in standard deviations (1, 2, 3)
    double covarianceSigma() const { return m_covarianceSigma; }
    // Each channel's bistatic range ellipse (foci: transmitter and receiver), through the estimated
    // target during a run, through the target's scenario position otherwise.
    void setShowRangeEllipses(bool show);
    bool showRangeEllipses() const { return m_showRangeEllipses; }

    // The item of an entity (nullptr if out of range, or not of that kind).
    map::PlatformItem *platformItem(const EntityRef &entity) const;
    map::ZoneItem *zoneItem(const EntityRef &zone) const;
    std::vector<map::ZoneItem *> zoneItems() const;
    // Every platform, target and track on the map, in scene coordinates (empty rect if nothing).
    QRectF contentBounds() const;
    // Up to perTrack points of each run track, scene coordinates.
    std::vector<QPointF> trackSamples(int perTrack) const;
    // Every platform item (transmitters, receivers, targets).
    std::vector<map::PlatformItem *> platformItems() const;

    // Removes the selected entities (the Delete key; a main-window action can call it too).
    void deleteSelection();
    // Points the UAVs and targets among `entities` along a heading, as one undo step.
    void setHeadingOf(const QList<EntityRef> &entities, double headingDeg);

    // The context menu for a right-click at scenePos: on an item (Delete, heading presets) when
    // `item` is not null, else on empty space (Add ... here, Fit all). The caller owns the menu.
    QMenu *createContextMenu(const QPointF &scenePos, map::PlatformItem *item);

    // --- map::PlatformEditor and map::ZoneEditor: what the items ask for ---
    bool moveSelectionBy(const Vec2 &deltaM) override;
    bool reshapeZone(const EntityRef &zone, const Zone &shape) override;
    void showZoneMenu(const EntityRef &zone, const QPoint &screenPos) override;
    void setCourseOf(const EntityRef &entity, double headingDeg, std::optional<double> speedMps = {}) override;
    void endEditBurst() override;
    void refuseDrag() override; // say why nothing moves
    void showContextMenu(map::PlatformItem *item, const QPointF &scenePos, const QPoint &screenPos) override;
    void activate(const EntityRef &entity) override { emit entityActivated(entity); }

    // --- Rendering for export (MapView::renderMap) ---
    // Scales the pixel-sized symbols and line widths by `scale` and hides hover/selection marks.
    void beginExport(double scale);
    void endExport();
    bool isExporting() const override { return m_exporting; }
    double pixelScale() const { return m_pixelScale; }

signals:
    void toolChanged(MapScene::Tool tool);
    void fitAllRequested(); // "Fit all" from the context menu: the view fits
    void entityActivated(const msts::ui::EntityRef &entity); // double-click: e.g. show its properties
    void statusMessage(const QString &message); // a refused edit or drag, where the plans are, for the status bar

  protected:
    void mousePressEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent *event) override;
    void contextMenuEvent(QGraphicsSceneContextMenuEvent *event) override;

private:
    void syncItems();                 // items to the scenario (counts, names, positions)
    void updatePlatformDisplays();    // positions from the scenario or the latest step
    void updateEditableState();       // items locked while a run is shown
    void syncSelectionToDocument();
    void syncSelectionFromDocument();
    void updateRangeEllipses();
    void updatePlannedPaths();
    void updateHorizonPlans();
    void placeAt(EntityKind kind, const QPointF &scenePos, double metresPerPixel);
    // Says the step's words; adds its finished zone as one undoable edit (false, said why, when
    // the document refuses it), and then returns to Select unless keepTool (Shift was held).
    void finishDrawStep(const map::DrawStep &step, bool keepTool);
    bool addDrawnZone(const Zone &shape);
    // Validates `edited` (the edits it adds to the document's errors) and pushes it; otherwise
    // says why in the status bar and leaves the document unchanged.
    bool commitEdit(const Scenario &edited, const QString &text, int mergeKey = ScenarioDocument::NoMerge);

    QList<EntityRef> selectedEntities() const;
    std::vector<map::PlatformItem *> &itemsOf(EntityKind kind);
    const std::vector<map::PlatformItem *> &itemsOf(EntityKind kind) const;

    QPointer<ScenarioDocument> m_document;
    Tool m_tool = Tool::Select;
    const RunHistory *m_history = nullptr;
    double m_covarianceSigma = 2.0;
    bool m_showRangeEllipses = false;
    bool m_wasShowingRun = false;
    bool m_syncingSelection = false;
    bool m_exporting = false;
    double m_pixelScale = 1.0;
    double m_contextMetresPerPixel = 1.0;
    std::vector<map::PlatformItem *> m_transmitters;
    std::vector<map::PlatformItem *> m_receivers;
    std::vector<map::PlatformItem *> m_targets;

    std::unique_ptr<map::TrackOverlay> m_overlay;
    std::unique_ptr<map::PlannedPaths> m_plannedPaths;
    std::unique_ptr<map::HorizonPlans> m_horizonPlans;
    bool m_showHorizonPlans = false;
    std::unique_ptr<map::AirspaceItems> m_airspace;
    std::unique_ptr<map::ZoneDrawing> m_drawing;
};

} // namespace msts::ui
