#include "MapView.h"
#include <QApplication>
#include <QCursor>
#include <QResizeEvent>

#include "InformationOverlay.h"
#include "MapCoordinates.h"
#include "MapRenderer.h"
#include "MapScene.h"
#include "MapStyle.h"
#include "PlatformItem.h"
#include "RunHistory.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QTimer>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace msts::ui {
namespace {

constexpr double kFitMarginPx = 56.0;    // room for symbols, labels and the rulers
constexpr double kFitMinExtentM = 2000.0; // a single platform: show 2 km around it
constexpr double kWheelZoomPerNotch = 1.2;
constexpr double kKeyPanFraction = 0.12;

} // namespace

MapView::MapView(MapScene *scene, QWidget *parent)
    : QGraphicsView(scene, parent)
    , m_scene(scene)
{
    setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing | QPainter::SmoothPixmapTransform);
    // The rulers, scale bar and north arrow are fixed to the viewport: repaint it whole (no
    // scrolling of pixels), never cache the background.
    setViewportUpdateMode(FullViewportUpdate);
    setCacheMode(CacheNone);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setFrameShape(QFrame::NoFrame);
    // Wheel zoom keeps the point under the cursor fixed (AnchorUnderMouse, done exactly in
    // zoomAt() from the event position, so that it also holds for synthetic events).
    setTransformationAnchor(NoAnchor);
    setResizeAnchor(AnchorViewCenter);
    setRubberBandSelectionMode(Qt::IntersectsItemShape);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(200, 150);
    setScale(1.0 / 100.0);
    centerOn(0.0, 0.0);

    connect(scene, &MapScene::toolChanged, this, &MapView::updateToolMode);
    connect(scene, &MapScene::fitAllRequested, this, &MapView::fitAll);
    updateToolMode();
}

// --- Zoom and pan ---

void MapView::setScale(double pixelsPerMetre)
{
    const double s = std::clamp(pixelsPerMetre, kMinPixelsPerMetre, kMaxPixelsPerMetre);
    setTransform(QTransform::fromScale(s, s)); // uniform, no flip: MapCoordinates.h
    m_scene->setMetresPerPixel(1.0 / s);
}

void MapView::zoomAt(const QPointF &viewportPos, double factor)
{
    m_fitted = false;
    const QPointF anchor = mapToScene(viewportPos.toPoint());
    setScale(pixelsPerMetre() * factor);
    const QPointF centre(viewport()->width() / 2.0, viewport()->height() / 2.0);
    centerOn(anchor + (centre - viewportPos) / pixelsPerMetre());
}

void MapView::zoomBy(double factor)
{
    zoomAt(QPointF(viewport()->width() / 2.0, viewport()->height() / 2.0), factor);
}

void MapView::panBy(const QPointF &deltaPx)
{
    m_fitted = false;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - qRound(deltaPx.x()));
    verticalScrollBar()->setValue(verticalScrollBar()->value() - qRound(deltaPx.y()));
}

void MapView::fitAll()
{
    fitAllWithHeadroom(0.0);
}

void MapView::fitAllWithHeadroom(double fraction)
{
    QRectF r = m_scene->contentBounds();
    if (!std::isfinite(r.left()) || !std::isfinite(r.top()) || !std::isfinite(r.width()) || !std::isfinite(r.height()))
        r = QRectF(); // a non-finite estimate: fit the rest (the platforms)
    if (!r.isNull())
        r.adjust(-fraction * r.width(), -fraction * r.height(), fraction * r.width(), fraction * r.height());
    if (r.isNull())
        r = QRectF(-kFitMinExtentM / 2, -kFitMinExtentM / 2, kFitMinExtentM, kFitMinExtentM);
    const QPointF centre = r.center();
    const double w = std::max(r.width(), kFitMinExtentM);
    const double h = std::max(r.height(), kFitMinExtentM);
    // The margin keeps labels and arrows in view; on a small map (a 900 x 560 window) a fixed 56 px
    // would leave the content a sliver.
    const double margin = std::min<double>(kFitMarginPx, 0.12 * std::min(viewport()->width(), viewport()->height()));
    const double availableW = std::max(40.0, viewport()->width() - 2 * margin - map::kRulerPx);
    const double availableH = std::max(40.0, viewport()->height() - 2 * margin - map::kRulerPx);
    setScale(std::min(availableW / w, availableH / h));
    // The scene grows to hold what is fitted (a run can leave the initial +- 10,000 km).
    const QRectF needed(centre.x() - w, centre.y() - h, 2 * w, 2 * h);
    if (!sceneRect().contains(needed))
        m_scene->setSceneRect(sceneRect().united(needed));
    // Centre in the part of the viewport the rulers leave free.
    centerOn(centre - QPointF(map::kRulerPx / 2, -map::kRulerPx / 2) / pixelsPerMetre());
    m_fitted = true;
}

void MapView::followRun(const RunHistory &h, bool last)
{
    constexpr double kFollowMarginPx = 40.0; // less than the fit's margin, or every refit would trigger the next
    constexpr double kFollowHeadroom = 0.15; // of the content's size on every side: refits stay rare
    if (h.isEmpty() || (!last && m_followClock.isValid() && m_followClock.elapsed() < 500))
        return;
    if (userHoldsTheMap()) {
        m_finalFollowPending = m_finalFollowPending || last; // done when the cursor moves off (mouseMoveEvent)
        return;
    }
    m_finalFollowPending = false;
    m_followClock.start();
    const QRectF visible = mapToScene(viewport()->rect()).boundingRect();
    // Far enough inside the edges that a platform's symbol, label and heading arrow stay visible.
    const double margin = kFollowMarginPx / pixelsPerMetre();
    const QRectF inner = visible.adjusted(margin, margin, -margin, -margin);
    bool outside = false;
    for (const PlatformRecord &p : h.latest().platforms)
        outside = outside || !inner.contains(MapScene::scenePointFor(p.positionM));
    for (const TrackRecord &t : h.latest().tracks)
        outside = outside || !inner.contains(MapScene::scenePointFor(positionOf(t.truth)));
    if (outside)
        fitAllWithHeadroom(kFollowHeadroom);
}

bool MapView::userHoldsTheMap() const
{
    if (!underMouse())
        return false;
    // A zone is no reason to hold still: it is often most of the map, and stays where it is.
    const QGraphicsItem *hovered = itemAt(viewport()->mapFromGlobal(QCursor::pos()));
    return QApplication::mouseButtons() != Qt::NoButton ||
           (hovered && (hovered->flags() & QGraphicsItem::ItemIsSelectable) && hovered->type() != map::itemtype::Zone);
}

void MapView::resizeEvent(QResizeEvent *event)
{
    QGraphicsView::resizeEvent(event);
    // A view the user has not zoomed or panned since the last fit stays fitted (the docks and
    // toolbars settle after the first fit, and a window is resized).
    if (m_fitted && !m_refitQueued) {
        m_refitQueued = true;
        QTimer::singleShot(0, this, [this] {
            m_refitQueued = false;
            if (m_fitted)
                fitAll();
        });
    }
}

void MapView::showEvent(QShowEvent *event)
{
    QGraphicsView::showEvent(event);
    if (!m_fittedOnce) {
        m_fittedOnce = true;
        // After the layout has given the viewport its final size.
        QTimer::singleShot(0, this, &MapView::fitAll);
    }
}

// --- Drawing ---

void MapView::drawBackground(QPainter *painter, const QRectF &rect)
{
    map::drawGrid(painter, rect, pixelsPerMetre(), m_scene->pixelScale());
}

void MapView::setInformationOverlay(const map::InformationOverlay *overlay)
{
    m_information = overlay;
    if (overlay)
        connect(overlay, &map::InformationOverlay::heatMapChanged, viewport(), qOverload<>(&QWidget::update));
    viewport()->update();
}

void MapView::drawForeground(QPainter *painter, const QRectF &)
{
    painter->save();
    // From scene coordinates to viewport pixels. The painter maps viewport pixels to the device:
    // the identity on screen, the export target's scale in renderMap().
    painter->setWorldTransform(viewportTransform().inverted() * painter->worldTransform());
    const QRectF vp(QPointF(0, 0), QSizeF(viewport()->size()));
    map::drawRulers(painter, vp, viewportTransform());
    map::drawScaleBar(painter, vp, pixelsPerMetre());
    map::drawNorthArrow(painter, vp);
    if (m_scene->isShowingRun()) {
        map::LegendInfo info;
        info.timeS = m_scene->runHistory()->shown().timeS;
        info.replay = m_scene->runHistory()->replayPoint().has_value();
        info.sigma = m_scene->covarianceSigma();
        info.rangeEllipses = m_scene->showRangeEllipses();
        info.targetColor = map::style::targetColor(0);
        info.estimateColor = map::style::estimateColor(0);
        info.receiverColor = map::style::receiverColor(0);
        // On a map squeezed by the docks (a 900 x 560 window) the legend would hide the run: it
        // stays out while it would cover more than a quarter of the view.
        const QSizeF legend = map::legendSize(info);
        if (legend.width() * legend.height() <= 0.25 * vp.width() * vp.height())
            map::drawLegend(painter, legendPosition(legend), info);
    }
    if (m_information && m_information->heatMapShown())
        map::drawHeatMapBar(painter, vp, m_information->heatMap(), m_information->receiverName());
    painter->restore();
}

QPointF MapView::legendPosition(const QSizeF &size)
{
    // The corner (top-left, top-right below the north arrow, bottom-right, bottom-left above the
    // scale bar) that covers the fewest platforms and track points.
    const double w = viewport()->width();
    const double h = viewport()->height();
    const double m = 10.0;
    const QPointF corners[] = {
        {map::kRulerPx + m, m},
        {w - size.width() - m, 66.0},
        {w - size.width() - m, h - map::kRulerPx - m - size.height()},
        {map::kRulerPx + m, h - map::kRulerPx - 52.0 - size.height()},
    };
    int scores[4] = {0, 0, 0, 0};
    const std::vector<QPointF> samples = m_scene->trackSamples(300);
    const std::vector<map::PlatformItem *> platforms = m_scene->platformItems();
    const QTransform toViewport = viewportTransform();
    for (int c = 0; c < 4; ++c) {
        const QRectF r = QRectF(corners[c], size).adjusted(-12, -12, 12, 12);
        for (const QPointF &p : samples)
            scores[c] += r.contains(toViewport.map(p)) ? 1 : 0;
        for (const map::PlatformItem *p : platforms) // a symbol and its label weigh more
            scores[c] += r.adjusted(-30, -15, 30, 15).contains(toViewport.map(p->pos())) ? 40 : 0;
    }
    int best = 0;
    for (int c = 1; c < 4; ++c)
        if (scores[c] < scores[best])
            best = c;
    if (scores[best] + 3 < scores[m_legendCorner])
        m_legendCorner = best;
    return corners[m_legendCorner];
}

void MapView::renderMap(QPainter *painter, const QRectF &target)
{
    const QRectF source(QPointF(0, 0), QSizeF(viewport()->size()));
    if (source.isEmpty() || target.isEmpty())
        return;
    const double scale = std::min(target.width() / source.width(), target.height() / source.height());
    QRectF fitted(QPointF(0, 0), source.size() * scale);
    fitted.moveCenter(target.center());
    painter->save();
    painter->fillRect(target, map::style::background());
    painter->setRenderHints(renderHints());
    painter->setClipRect(fitted, Qt::IntersectClip);
    // Symbols are pixel-sized (they ignore the view's scale, so a painter scale would not reach
    // them): scale them, and the line widths, with the target.
    m_scene->beginExport(scale);
    render(painter, fitted, source.toRect(), Qt::IgnoreAspectRatio);
    m_scene->endExport();
    painter->restore();
}

// --- Mouse and keys ---

void MapView::updateToolMode()
{
    if (m_scene->tool() == MapScene::Tool::Select) {
        setDragMode(ScrollHandDrag); // left drag on empty space pans; the hand cursor says so
    } else {
        setDragMode(NoDrag);
        viewport()->setCursor(Qt::CrossCursor);
    }
}

void MapView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::MiddleButton) {
        m_middlePanning = true;
        m_lastPanPos = event->position();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    // Shift (replace) or Ctrl (add) + left drag on empty space: rubber-band selection.
    if (event->button() == Qt::LeftButton && m_scene->tool() == MapScene::Tool::Select
        && (event->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier))) {
        m_rubberBandGesture = true;
        setDragMode(RubberBandDrag);
    }
    QGraphicsView::mousePressEvent(event);
}

void MapView::mouseMoveEvent(QMouseEvent *event)
{
    if (m_middlePanning) {
        panBy(event->position() - m_lastPanPos);
        m_lastPanPos = event->position();
        event->accept();
    } else {
        if (dragMode() == ScrollHandDrag && (event->buttons() & Qt::LeftButton))
            m_fitted = false; // Qt pans by the scroll bars: the user's view, no more refits
        QGraphicsView::mouseMoveEvent(event);
    }
    const Vec2 eastNorth = map::toEastNorth(mapToScene(event->position().toPoint()));
    emit cursorMoved(QPointF(eastNorth.x(), eastNorth.y()));
    // The run's end was not brought into view while the cursor held an item: now it is.
    if (m_finalFollowPending && !userHoldsTheMap() && m_scene->runHistory())
        followRun(*m_scene->runHistory(), true);
}

void MapView::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_middlePanning && event->button() == Qt::MiddleButton) {
        m_middlePanning = false;
        updateToolMode();
        if (m_scene->tool() == MapScene::Tool::Select)
            viewport()->setCursor(Qt::OpenHandCursor);
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
    if (m_rubberBandGesture && event->button() == Qt::LeftButton) {
        m_rubberBandGesture = false;
        updateToolMode();
    }
}

void MapView::wheelEvent(QWheelEvent *event)
{
    const double notches = event->angleDelta().y() / 120.0; // 120 units = one notch of 15 deg
    if (notches == 0.0) {
        event->ignore();
        return;
    }
    zoomAt(event->position(), std::pow(kWheelZoomPerNotch, notches));
    event->accept();
}

void MapView::keyPressEvent(QKeyEvent *event)
{
    const QPointF step(viewport()->width() * kKeyPanFraction, viewport()->height() * kKeyPanFraction);
    switch (event->key()) {
    case Qt::Key_Left:
        panBy({step.x(), 0.0});
        return;
    case Qt::Key_Right:
        panBy({-step.x(), 0.0});
        return;
    case Qt::Key_Up:
        panBy({0.0, step.y()});
        return;
    case Qt::Key_Down:
        panBy({0.0, -step.y()});
        return;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoomBy(1.25);
        return;
    case Qt::Key_Minus:
        zoomBy(1.0 / 1.25);
        return;
    case Qt::Key_Backspace:
        if (m_scene->isDrawingZone()) { // while drawing a polygon: forget its last vertex
            m_scene->removeLastDraftVertex();
            return;
        }
        [[fallthrough]];
    case Qt::Key_Delete:
        m_scene->deleteSelection();
        return;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        if (m_scene->isDrawingZone()) {
            m_scene->closeZoneDraft();
            return;
        }
        break;
    case Qt::Key_Escape: // also cancels a zone being drawn
        if (m_scene->tool() != MapScene::Tool::Select)
            m_scene->setTool(MapScene::Tool::Select);
        else
            m_scene->clearSelection();
        return;
    default:
        break;
    }
    QGraphicsView::keyPressEvent(event);
}

} // namespace msts::ui
