#include "MapScene.h"

#include "AirspaceItems.h"
#include "HeadingHandle.h"
#include "HorizonPlans.h"
#include "MapCoordinates.h"
#include "PlannedPaths.h"
#include "PlatformItem.h"
#include "RunDisplay.h"
#include "RunHistory.h"
#include "TrackOverlay.h"
#include "ZoneDrawing.h"
#include "ZoneItems.h"
#include "panels/ValidationMessage.h"

#include <QGraphicsSceneContextMenuEvent>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QMenu>

#include <algorithm>
#include <cmath>

namespace msts::ui {

using map::PlatformDisplay;
using map::PlatformItem;

namespace {

// The map's extent: +-10 000 km around the origin (the view pans within it).
constexpr double kSceneHalfExtentM = 1.0e7;

// The view's metres per pixel, from the viewport a mouse event came from (1 if unknown).
double metresPerPixelOf(const QWidget *viewport)
{
    const auto *view = viewport ? qobject_cast<const QGraphicsView *>(viewport->parentWidget()) : nullptr;
    if (!view || view->transform().m11() <= 0.0)
        return 1.0;
    return 1.0 / view->transform().m11();
}

EntityKind kindOf(MapScene::Tool tool)
{
    switch (tool) {
    case MapScene::Tool::PlaceTransmitter:
        return EntityKind::Transmitter;
    case MapScene::Tool::PlaceTarget:
        return EntityKind::Target;
    case MapScene::Tool::DrawNoFlyCircle:
    case MapScene::Tool::DrawNoFlyPolygon:
        return EntityKind::NoFlyZone;
    case MapScene::Tool::DrawKeepInCircle:
    case MapScene::Tool::DrawKeepInPolygon:
        return EntityKind::KeepIn;
    case MapScene::Tool::PlaceReceiver:
    case MapScene::Tool::Select:
        break;
    }
    return EntityKind::Receiver;
}

bool drawsZone(MapScene::Tool tool) { return isZone(kindOf(tool)); }

bool drawsCircle(MapScene::Tool tool)
{
    return tool == MapScene::Tool::DrawNoFlyCircle || tool == MapScene::Tool::DrawKeepInCircle;
}

map::DrawShape drawShape(MapScene::Tool tool)
{
    return drawsCircle(tool) ? map::DrawShape::Circle : map::DrawShape::Polygon;
}

} // namespace

MapScene::MapScene(ScenarioDocument *document, QObject *parent)
    : QGraphicsScene(parent), m_document(document), m_overlay(std::make_unique<map::TrackOverlay>(this)),
      m_plannedPaths(std::make_unique<map::PlannedPaths>(this)),
      m_horizonPlans(std::make_unique<map::HorizonPlans>(this)),
      m_airspace(std::make_unique<map::AirspaceItems>(this, this)), m_drawing(std::make_unique<map::ZoneDrawing>(this))
{
    setSceneRect(-kSceneHalfExtentM, -kSceneHalfExtentM, 2 * kSceneHalfExtentM, 2 * kSceneHalfExtentM);
    // Few items, many of them changing every frame during a run: no BSP index.
    setItemIndexMethod(NoIndex);
    connect(document, &ScenarioDocument::scenarioChanged, this, &MapScene::syncItems);
    connect(document, &ScenarioDocument::selectionChanged, this, &MapScene::syncSelectionFromDocument);
    connect(this, &QGraphicsScene::selectionChanged, this, &MapScene::syncSelectionToDocument);
    syncItems();
}

MapScene::~MapScene()
{
    // Leave the document alone while the base class deletes the items.
    disconnect(this, &QGraphicsScene::selectionChanged, this, &MapScene::syncSelectionToDocument);
    m_overlay.reset();
}

QPointF MapScene::scenePointFor(const Vec2 &eastNorthM) { return map::toScene(eastNorthM); }

Vec2 MapScene::eastNorthFor(const QPointF &scenePoint) { return map::toEastNorth(scenePoint); }

void MapScene::setTool(Tool tool)
{
    if (tool == m_tool)
        return;
    m_drawing->cancel();
    m_tool = tool;
    emit toolChanged(tool);
}

void MapScene::setMetresPerPixel(double metresPerPixel) { m_airspace->setMetresPerPixel(metresPerPixel); }

// --- Items ---

std::vector<PlatformItem *> &MapScene::itemsOf(EntityKind kind)
{
    switch (kind) {
    case EntityKind::Transmitter:
        return m_transmitters;
    case EntityKind::Receiver:
        return m_receivers;
    case EntityKind::NoFlyZone:
    case EntityKind::KeepIn: {
        static std::vector<PlatformItem *> none; // zones have ZoneItems
        none.clear();
        return none;
    }
    case EntityKind::Target:
        break;
    }
    return m_targets;
}

const std::vector<PlatformItem *> &MapScene::itemsOf(EntityKind kind) const
{
    return const_cast<MapScene *>(this)->itemsOf(kind);
}

PlatformItem *MapScene::platformItem(const EntityRef &entity) const
{
    const auto &items = itemsOf(entity.kind);
    return entity.index >= 0 && entity.index < static_cast<int>(items.size()) ? items[entity.index] : nullptr;
}

map::ZoneItem *MapScene::zoneItem(const EntityRef &zone) const { return m_airspace->item(zone); }

std::vector<map::ZoneItem *> MapScene::zoneItems() const { return m_airspace->items(); }

void MapScene::syncItems()
{
    if (!m_document)
        return;
    const Scenario &s = m_document->scenario();
    // Items are reused by index; removing from the middle shifts which entity an item shows, and
    // the document's selection (pruned already) is reapplied at the end.
    m_syncingSelection = true;
    auto resize = [this](std::vector<PlatformItem *> &items, std::size_t n, auto make) {
        while (items.size() > n) {
            delete items.back();
            items.pop_back();
        }
        while (items.size() < n) {
            PlatformItem *item = make(static_cast<int>(items.size()));
            item->setEditor(this);
            item->setEditable(isEditable());
            if (m_pixelScale != 1.0)
                item->setTransform(QTransform::fromScale(m_pixelScale, m_pixelScale));
            addItem(item);
            items.push_back(item);
        }
    };
    resize(m_transmitters, s.transmitters.size(), [](int i) { return new map::TransmitterItem(i); });
    resize(m_receivers, s.receivers.size(), [](int i) { return new map::ReceiverItem(i); });
    resize(m_targets, s.targets.size(), [](int i) { return new map::TargetItem(i); });
    m_airspace->sync(s.airspace);
    m_syncingSelection = false;
    updateEditableState();
    updatePlatformDisplays();
    updateRangeEllipses();
    updatePlannedPaths();
    syncSelectionFromDocument();
}

void MapScene::updateEditableState()
{
    const bool run = isShowingRun();
    if (run == m_wasShowingRun)
        return;
    m_wasShowingRun = run;
    for (auto *list : {&m_transmitters, &m_receivers, &m_targets})
        for (PlatformItem *item : *list)
            item->setEditable(!run);
}

void MapScene::updatePlatformDisplays()
{
    if (!m_document)
        return;
    const Scenario &s = m_document->scenario();
    const RunHistory *run = isShowingRun() ? m_history : nullptr;
    const std::pair<std::vector<PlatformItem *> *, std::vector<PlatformDisplay>> kinds[] = {
        {&m_transmitters, map::transmitterDisplays(s, run)},
        {&m_receivers, map::receiverDisplays(s, run)},
        {&m_targets, map::targetDisplays(s, run)}};
    for (const auto &[items, displays] : kinds)
        for (std::size_t i = 0; i < items->size() && i < displays.size(); ++i)
            (*items)[i]->setDisplay(displays[i]);
}

void MapScene::updatePlannedPaths()
{
    if (m_document)
        m_plannedPaths->update(m_document->scenario(), !isShowingRun());
}

void MapScene::updateRangeEllipses()
{
    std::vector<map::RangeChannel> channels;
    if (m_showRangeEllipses && m_document)
        channels = map::rangeChannels(m_document->scenario(), isShowingRun() ? m_history : nullptr);
    m_overlay->setRangeChannels(channels);
}

// --- Run ---

void MapScene::setRunHistory(const RunHistory *history)
{
    m_history = history;
    m_overlay->clearRun();
    refreshRun();
}

bool MapScene::isShowingRun() const { return m_history && !m_history->isEmpty() && m_history->lastStep() > 0; }

void MapScene::refreshRun()
{
    const bool run = isShowingRun();
    if (run)
        m_overlay->update(*m_history, m_covarianceSigma);
    else if (m_overlay->hasRun())
        m_overlay->clearRun();
    updateEditableState();
    updatePlatformDisplays();
    updateRangeEllipses();
    updatePlannedPaths();
    updateHorizonPlans();
    update(); // the views' legend and clock (drawn in the foreground)
}

void MapScene::setShowHorizonPlans(bool show)
{
    if (show == m_showHorizonPlans)
        return;
    m_showHorizonPlans = show;
    updateHorizonPlans();
    // The plan spans H V dt, a kilometre or so: a dot at a whole scenario's scale. Say where it is.
    if (show && m_horizonPlans->shownCount() > 0)
        emit statusMessage(tr("Dashed: each UAV's plan %1 steps ahead (%2 km); zoom in on a UAV to see it")
                               .arg(m_horizonPlans->steps())
                               .arg(m_horizonPlans->longestM() / 1000.0, 0, 'f', 1));
}

void MapScene::updateHorizonPlans()
{
    const bool run = isShowingRun() && m_document;
    m_horizonPlans->update(run ? &m_history->shown() : nullptr,
                           run ? static_cast<int>(m_document->scenario().transmitters.size()) : 0, m_showHorizonPlans);
}

void MapScene::setCovarianceSigma(double sigma)
{
    if (!(sigma > 0.0) || sigma == m_covarianceSigma)
        return;
    m_covarianceSigma = sigma;
    if (isShowingRun())
        m_overlay->update(*m_history, m_covarianceSigma);
    update();
}

void MapScene::setShowRangeEllipses(bool show)
{
    if (show == m_showRangeEllipses)
        return;
    m_showRangeEllipses = show;
    updateRangeEllipses();
    update();
}

QRectF MapScene::contentBounds() const
{
    QRectF r = m_overlay->bounds();
    for (const auto *list : {&m_transmitters, &m_receivers, &m_targets})
        for (const PlatformItem *item : *list) {
            const QRectF point(item->pos() - QPointF(0.5, 0.5), QSizeF(1.0, 1.0));
            r = r.isNull() ? point : r.united(point);
        }
    if (const QRectF zones = m_airspace->bounds(); !zones.isNull())
        r = r.isNull() ? zones : r.united(zones);
    return r;
}

std::vector<QPointF> MapScene::trackSamples(int perTrack) const
{
    std::vector<QPointF> points;
    m_overlay->appendSamples(points, perTrack);
    return points;
}

std::vector<PlatformItem *> MapScene::platformItems() const
{
    std::vector<PlatformItem *> items = m_transmitters;
    items.insert(items.end(), m_receivers.begin(), m_receivers.end());
    items.insert(items.end(), m_targets.begin(), m_targets.end());
    return items;
}

// --- Selection ---

QList<EntityRef> MapScene::selectedEntities() const
{
    QList<EntityRef> refs;
    for (const auto *list : {&m_transmitters, &m_receivers, &m_targets})
        for (const PlatformItem *item : *list)
            if (item->isSelected())
                refs.push_back(item->entity());
    for (const map::ZoneItem *item : zoneItems())
        if (item->isSelected())
            refs.push_back(item->entity());
    return refs;
}

void MapScene::syncSelectionToDocument()
{
    if (m_syncingSelection || !m_document)
        return;
    m_syncingSelection = true;
    m_document->setSelection(selectedEntities());
    m_syncingSelection = false;
}

void MapScene::syncSelectionFromDocument()
{
    if (m_syncingSelection || !m_document)
        return;
    m_syncingSelection = true;
    const QList<EntityRef> &selection = m_document->selection();
    for (auto *list : {&m_transmitters, &m_receivers, &m_targets})
        for (PlatformItem *item : *list)
            item->setSelected(selection.contains(item->entity()));
    for (map::ZoneItem *item : zoneItems())
        item->setSelected(selection.contains(item->entity()));
    m_syncingSelection = false;
}

// --- Edits ---

void MapScene::refuseDrag()
{
    emit statusMessage(tr("The map shows the run: reset it to drag platforms to new start positions."));
}

void MapScene::placeAt(EntityKind kind, const QPointF &scenePos, double metresPerPixel)
{
    if (!m_document)
        return;
    m_document->addEntity(kind, map::roundToPixel(map::toEastNorth(scenePos), metresPerPixel));
}

bool MapScene::commitEdit(const Scenario &edited, const QString &text, int mergeKey)
{
    if (!m_document)
        return false;
    if (const QStringList errors = panels::newValidationErrors(m_document->scenario(), edited); !errors.isEmpty()) {
        emit statusMessage(tr("%1: not applied. %2").arg(text, errors.join(QLatin1Char(' '))));
        return false;
    }
    m_document->edit(edited, text, mergeKey);
    return true;
}

bool MapScene::moveSelectionBy(const Vec2 &deltaM)
{
    const QList<EntityRef> refs = selectedEntities();
    if (refs.isEmpty() || !m_document)
        return false;
    // Zones are where the scenario has them even during a run; platforms are not.
    const bool platforms = std::any_of(refs.begin(), refs.end(), [](const EntityRef &e) { return !isZone(e.kind); });
    if (platforms && !isEditable())
        return false;
    return commitEdit(m_document->withMoved(refs, deltaM), m_document->moveText(refs), ScenarioDocument::MoveMerge);
}

bool MapScene::reshapeZone(const EntityRef &zone, const Zone &shape)
{
    if (!m_document || !m_document->zoneOf(zone))
        return false;
    Scenario s = m_document->scenario();
    if (zone.kind == EntityKind::KeepIn)
        s.airspace.keepIn = shape;
    else
        s.airspace.noFly[static_cast<std::size_t>(zone.index)] = shape;
    return commitEdit(s, tr("Reshape %1").arg(m_document->nameOf(zone)), ScenarioDocument::ZoneShapeMerge);
}

void MapScene::showZoneMenu(const EntityRef &zone, const QPoint &screenPos)
{
    if (!m_document || !m_document->zoneOf(zone))
        return;
    if (!m_document->selection().contains(zone))
        m_document->setSelection({zone});
    QMenu menu;
    const QList<EntityRef> refs = m_document->selection();
    QAction *remove = menu.addAction(refs.size() == 1 ? tr("Delete %1").arg(m_document->nameOf(zone))
                                                      : tr("Delete %n items", "", int(refs.size())));
    remove->setShortcut(QKeySequence::Delete); // shown only: the view handles the key
    connect(remove, &QAction::triggered, this, &MapScene::deleteSelection);
    menu.exec(screenPos);
}

void MapScene::setCourseOf(const EntityRef &entity, double headingDeg, std::optional<double> speedMps)
{
    if (!isEditable() || !m_document || entity.index < 0 || entity.index >= m_document->count(entity.kind))
        return;
    const Scenario &s = m_document->scenario();
    double speed = 0.0;
    if (entity.kind == EntityKind::Receiver)
        speed = s.receivers[entity.index].speedMps;
    else if (entity.kind == EntityKind::Target)
        speed = s.targets[entity.index].speedMps;
    else
        return;
    m_document->setCourse(entity, headingDeg, speedMps.value_or(speed), ScenarioDocument::CourseMerge);
}

void MapScene::endEditBurst()
{
    if (m_document)
        m_document->finishEditBurst();
}

void MapScene::deleteSelection()
{
    if (!m_document)
        return;
    const QList<EntityRef> refs = m_document->selection();
    if (refs.isEmpty())
        return;
    if (!m_document->removeEntities(refs))
        emit statusMessage(tr("Not deleted: a scenario needs at least one transmitter, one UAV and one target."));
}

void MapScene::setHeadingOf(const QList<EntityRef> &entities, double headingDeg)
{
    if (!m_document)
        return;
    Scenario s = m_document->scenario();
    int changed = 0;
    for (const EntityRef &e : entities) {
        if (e.kind == EntityKind::Receiver && e.index < static_cast<int>(s.receivers.size())) {
            s.receivers[e.index].headingDeg = headingDeg;
            ++changed;
        } else if (e.kind == EntityKind::Target && e.index < static_cast<int>(s.targets.size())) {
            s.targets[e.index].headingDeg = headingDeg;
            ++changed;
        }
    }
    if (changed == 1)
        m_document->edit(s, tr("Set course of %1").arg(m_document->nameOf(entities.front())));
    else if (changed > 1)
        m_document->edit(s, tr("Set heading of %n items", "", changed));
}

// --- Drawing zones ---

bool MapScene::isDrawingZone() const { return m_drawing->isActive(); }

bool MapScene::addDrawnZone(const Zone &shape)
{
    if (!m_document)
        return false;
    const EntityKind kind = kindOf(m_tool);
    const bool replacing = kind == EntityKind::KeepIn && m_document->count(EntityKind::KeepIn) > 0;
    EntityRef added;
    const Scenario s = m_document->withZoneAdded(kind, shape, &added);
    if (!commitEdit(s, m_document->zoneAdditionText(kind)))
        return false;
    m_document->setSelection({added});
    if (replacing)
        emit statusMessage(tr("The new keep-in area replaced the old one (Undo brings it back)."));
    return true;
}

void MapScene::finishDrawStep(const map::DrawStep &step, bool keepTool)
{
    if (!step.message.isEmpty())
        emit statusMessage(step.message);
    // A refused zone (a polygon's edges cross, it covers a UAV) said why; a polygon stays drawn to
    // be corrected.
    if (!step.shape || !addDrawnZone(*step.shape))
        return;
    m_drawing->cancel();
    if (!keepTool)
        setTool(Tool::Select);
}

void MapScene::closeZoneDraft()
{
    if (drawsZone(m_tool) && !drawsCircle(m_tool))
        finishDrawStep(m_drawing->close(), false);
}

bool MapScene::removeLastDraftVertex() { return m_drawing->removeLastVertex(); }

// --- Mouse ---

void MapScene::mousePressEvent(QGraphicsSceneMouseEvent *event)
{
    if (drawsZone(m_tool)) { // nothing to select or place; another button does what it does
        if (event->button() == Qt::LeftButton) {
            finishDrawStep(m_drawing->press(drawShape(m_tool), map::toEastNorth(event->scenePos()),
                                            metresPerPixelOf(event->widget())),
                           true);
            event->accept();
        } else {
            QGraphicsScene::mousePressEvent(event);
        }
        return;
    }
    if (m_tool != Tool::Select && event->button() == Qt::LeftButton) {
        placeAt(kindOf(m_tool), event->scenePos(), metresPerPixelOf(event->widget()));
        if (!(event->modifiers() & Qt::ShiftModifier))
            setTool(Tool::Select);
        event->accept();
        return;
    }
    QGraphicsScene::mousePressEvent(event);
}

void MapScene::mouseMoveEvent(QGraphicsSceneMouseEvent *event)
{
    if (!drawsZone(m_tool)) {
        QGraphicsScene::mouseMoveEvent(event);
        return;
    }
    finishDrawStep(m_drawing->move(map::toEastNorth(event->scenePos()), event->buttons() & Qt::LeftButton), true);
    event->accept();
}

void MapScene::mouseReleaseEvent(QGraphicsSceneMouseEvent *event)
{
    if (!drawsZone(m_tool) || event->button() != Qt::LeftButton) {
        QGraphicsScene::mouseReleaseEvent(event);
        return;
    }
    finishDrawStep(
        m_drawing->release(drawShape(m_tool), map::toEastNorth(event->scenePos()), metresPerPixelOf(event->widget())),
        event->modifiers() & Qt::ShiftModifier);
    event->accept();
}

void MapScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent *event)
{
    if (drawsZone(m_tool) && event->button() == Qt::LeftButton) {
        finishDrawStep(m_drawing->doubleClick(drawShape(m_tool), map::toEastNorth(event->scenePos()),
                                              metresPerPixelOf(event->widget())),
                       event->modifiers() & Qt::ShiftModifier);
        event->accept();
        return;
    }
    if (m_tool != Tool::Select && event->button() == Qt::LeftButton) {
        mousePressEvent(event);
        return;
    }
    QGraphicsScene::mouseDoubleClickEvent(event);
}

void MapScene::contextMenuEvent(QGraphicsSceneContextMenuEvent *event)
{
    QGraphicsScene::contextMenuEvent(event); // an item under the cursor shows its own menu
    if (event->isAccepted())
        return;
    m_contextMetresPerPixel = metresPerPixelOf(event->widget());
    std::unique_ptr<QMenu> menu(createContextMenu(event->scenePos(), nullptr));
    menu->exec(event->screenPos());
    event->accept();
}

void MapScene::showContextMenu(PlatformItem *item, const QPointF &scenePos, const QPoint &screenPos)
{
    if (!item->isSelected()) {
        clearSelection();
        item->setSelected(true);
    }
    std::unique_ptr<QMenu> menu(createContextMenu(scenePos, item));
    menu->exec(screenPos);
}

QMenu *MapScene::createContextMenu(const QPointF &scenePos, PlatformItem *item)
{
    auto *menu = new QMenu;
    if (item) {
        QList<EntityRef> refs = selectedEntities();
        if (!refs.contains(item->entity()))
            refs = {item->entity()};
        QAction *remove = menu->addAction(refs.size() == 1 ? tr("Delete %1").arg(item->display().name)
                                                           : tr("Delete %n items", "", int(refs.size())));
        remove->setShortcut(QKeySequence::Delete); // shown only: the view handles the key
        connect(remove, &QAction::triggered, this, [this, refs] {
            if (!m_document->removeEntities(refs))
                emit statusMessage(tr("Not deleted: a scenario needs at least one transmitter, one UAV and one target."));
        });
        const bool steerable = std::any_of(refs.begin(), refs.end(), [](const EntityRef &e) { return e.kind != EntityKind::Transmitter; });
        if (steerable) {
            QMenu *heading = menu->addMenu(tr("Heading"));
            const std::pair<QString, double> presets[] = {
                {tr("North (90\u00b0)"), 90.0}, {tr("East (0\u00b0)"), 0.0}, {tr("South (\u221290\u00b0)"), -90.0}, {tr("West (180\u00b0)"), 180.0}};
            for (const auto &[text, deg] : presets) {
                QAction *a = heading->addAction(text);
                connect(a, &QAction::triggered, this, [this, refs, deg] { setHeadingOf(refs, deg); });
            }
        }
        return menu;
    }
    const double mpp = m_contextMetresPerPixel;
    const std::pair<QString, EntityKind> adds[] = {{tr("Add transmitter here"), EntityKind::Transmitter},
                                                   {tr("Add UAV here"), EntityKind::Receiver},
                                                   {tr("Add target here"), EntityKind::Target}};
    for (const auto &[text, kind] : adds) {
        QAction *a = menu->addAction(text);
        connect(a, &QAction::triggered, this, [this, kind, scenePos, mpp] { placeAt(kind, scenePos, mpp); });
    }
    menu->addSeparator();
    QAction *fit = menu->addAction(tr("Fit all"));
    connect(fit, &QAction::triggered, this, &MapScene::fitAllRequested);
    return menu;
}

// --- Export ---

void MapScene::beginExport(double scale)
{
    m_exporting = true;
    m_pixelScale = scale;
    const QTransform t = QTransform::fromScale(scale, scale);
    for (auto *list : {&m_transmitters, &m_receivers, &m_targets})
        for (PlatformItem *item : *list)
            item->setTransform(t);
    m_airspace->setPixelScale(scale);
    m_overlay->setPixelScale(scale);
}

void MapScene::endExport()
{
    m_exporting = false;
    m_pixelScale = 1.0;
    for (auto *list : {&m_transmitters, &m_receivers, &m_targets})
        for (PlatformItem *item : *list)
            item->setTransform(QTransform());
    m_airspace->setPixelScale(1.0);
    m_overlay->setPixelScale(1.0);
}

} // namespace msts::ui
