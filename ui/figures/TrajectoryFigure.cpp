#include "TrajectoryFigure.h"

#include "ScenarioDocument.h"
#include "map/MapRenderer.h"
#include "map/MapScene.h"
#include "map/MapView.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace msts::ui {
namespace {

const QColor kTitleColor(0x33, 0x33, 0x33); // as the charts' titles

QFont titleFont()
{
    QFont f; // the application font, bold: as the charts' titles
    f.setBold(true);
    return f;
}

// Room around the tracks for the platform symbols, their labels and heading arrows (logical px,
// as MapView::fitAll leaves).
constexpr double kSymbolMarginPx = 56.0;
// The legend's place in the view's top-left corner (MapView::legendPosition) and a gap after it.
constexpr double kLegendInsetPx = 10.0;
constexpr double kLegendGapPx = 8.0;

// Fits the tracks into the view beside the legend rather than under it: the legend takes a column
// on the left or a row at the top, whichever leaves the tracks the larger scale, and the tracks
// are centred in the rest. The view then finds its top-left corner empty and puts the legend
// there. (MapView::fitAll centres the tracks in the whole view, where a legend may cover them.)
void fitBesideLegend(MapView &view, const MapScene &scene, const RunHistory &history)
{
    const QRectF bounds = scene.contentBounds(); // scene metres
    if (bounds.isEmpty()) {
        view.fitAll();
        return;
    }
    map::LegendInfo info; // what the view's legend will show, for its size
    info.timeS = history.lastTimeS();
    info.sigma = scene.covarianceSigma();
    info.rangeEllipses = scene.showRangeEllipses();
    const QSizeF legend = map::legendSize(info);
    const QSizeF viewport(view.viewport()->size());
    // Inside the rulers (left and bottom) and the symbol margins.
    const QRectF usable(map::kRulerPx + kSymbolMarginPx, kSymbolMarginPx,
                        viewport.width() - map::kRulerPx - 2 * kSymbolMarginPx,
                        viewport.height() - map::kRulerPx - 2 * kSymbolMarginPx);
    const double legendRight = map::kRulerPx + kLegendInsetPx + legend.width() + kLegendGapPx;
    const double legendBottom = kLegendInsetPx + legend.height() + kLegendGapPx;
    const QRectF beside(QPointF(std::max(usable.left(), legendRight), usable.top()), usable.bottomRight());
    const QRectF below(QPointF(usable.left(), std::max(usable.top(), legendBottom)), usable.bottomRight());
    const double w = std::max(bounds.width(), 1.0);
    const double h = std::max(bounds.height(), 1.0);
    const auto scaleIn = [&](const QRectF &area) { return std::min(area.width() / w, area.height() / h); };
    const QRectF area = scaleIn(beside) >= scaleIn(below) ? beside : below;
    const double pxPerMetre = scaleIn(area);
    if (!(pxPerMetre > 0.0)) {
        view.fitAll();
        return;
    }
    view.zoomBy(pxPerMetre / view.pixelsPerMetre());
    // The viewport's centre, in the scene, when the tracks' centre sits at the area's centre.
    const QPointF offsetPx = QPointF(viewport.width() / 2, viewport.height() / 2) - area.center();
    view.centerOn(bounds.center() + offsetPx / view.pixelsPerMetre());
}

} // namespace

void paintTrajectoryFigure(QPainter &painter, QSize size, double scale, const Scenario &scenario,
                           const RunHistory &history, const QString &title)
{
    const QFontMetricsF metrics(titleFont());
    const double titleH = std::ceil(metrics.height() * 2.0); // logical pixels
    const QSizeF logical(size.width() / scale, size.height() / scale);
    const QSize mapLogical(std::max(1, qRound(logical.width())), std::max(1, qRound(logical.height() - titleH)));

    ScenarioDocument document;
    document.reset(scenario);
    MapScene scene(&document);
    scene.setRunHistory(&history);
    MapView view(&scene);
    // Laid out and fitted like a window of the figure's logical size, never on a screen.
    view.setAttribute(Qt::WA_DontShowOnScreen);
    view.resize(mapLogical);
    view.show();
    fitBesideLegend(view, scene, history);

    painter.save();
    painter.fillRect(QRectF(QPointF(0, 0), QSizeF(size)), Qt::white);
    painter.save();
    painter.scale(scale, scale);
    painter.setFont(titleFont());
    painter.setPen(kTitleColor);
    painter.drawText(QRectF(0, 0, logical.width(), titleH), Qt::AlignCenter, title);
    painter.restore();
    // renderMap scales the view to the target itself, symbols and cosmetic line widths included.
    view.renderMap(&painter, QRectF(0, titleH * scale, size.width(), size.height() - titleH * scale));
    painter.restore();
}

} // namespace msts::ui
