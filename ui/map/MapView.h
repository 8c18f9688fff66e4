#pragma once
// The map canvas's view: East-North in km on an adaptive grid, a scale bar and a north arrow
// (drawn in viewport pixels, so they never scale), panning (middle drag, left drag on empty space
// in Select mode, the arrow keys), zoom around the cursor with the wheel, "fit all", and the
// keyboard (Delete removes the selection, Esc returns to Select, +/- zoom). Rubber-band selection
// is Shift+drag (Ctrl+drag adds to the selection) on empty space.
#include <QElapsedTimer>
#include <QGraphicsView>
#include <QPointF>

namespace msts::ui::map {
class InformationOverlay;
}

namespace msts::ui {
class RunHistory;

class MapScene;

class MapView : public QGraphicsView {
    Q_OBJECT

public:
    explicit MapView(MapScene *scene, QWidget *parent = nullptr);

    MapScene *mapScene() const { return m_scene; }

    // Fits every platform, target and track with a margin.
    void fitAll();
    // fitAll() with the content grown by `fraction` of its size on every side: a followed run
    // gets room to move into before the next refit.
    void fitAllWithHeadroom(double fraction);
    // "Follow the Run": refits (with headroom) when a UAV or a target of the history's latest
    // step is near an edge of the view or out of it. Twice a second at most, except for the run's
    // `last` step, which must end in view; never while the user holds a mouse button over the map
    // or hovers one of its items (the map would move under the cursor).
    void followRun(const RunHistory &history, bool last = false);
    // Zooms by `factor` (> 1: in) around the view centre, or around a viewport point.
    void zoomBy(double factor);
    void zoomAt(const QPointF &viewportPos, double factor);
    double pixelsPerMetre() const { return transform().m11(); }

    // Renders the current view (grid, items, overlays, rulers, scale bar, north arrow, legend)
    // into `target` of the painter, keeping the aspect ratio: PNG/SVG export and figures. For an
    // image without margins, give the target the viewport's aspect ratio (e.g. its size times 2).
    void renderMap(QPainter *painter, const QRectF &target);

    // The overlays whose colour bar the view draws (not owned; nullptr: none).
    void setInformationOverlay(const map::InformationOverlay *overlay);

    // Fit All reaches any extent (a diverged estimate 1e5 km away); the wheel stops here too.
    static constexpr double kMinPixelsPerMetre = 1e-8;         // 100,000 km per pixel
    static constexpr double kMaxPixelsPerMetre = 2.0;          // 0.5 m per pixel

signals:
    // The cursor's position on the map, East-North metres (x east, y north): for a status bar.
    void cursorMoved(const QPointF &eastNorthM);

protected:
    void drawBackground(QPainter *painter, const QRectF &rect) override;
    void drawForeground(QPainter *painter, const QRectF &rect) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void showEvent(QShowEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

  private:
    void updateToolMode();
    void setScale(double pixelsPerMetre);
    void panBy(const QPointF &deltaPx);
    // The user drags, or the cursor rests on an item: the map must not move under it.
    bool userHoldsTheMap() const;
    QPointF legendPosition(const QSizeF &size);

    MapScene *m_scene;
    const map::InformationOverlay *m_information = nullptr;
    bool m_middlePanning = false;
    bool m_rubberBandGesture = false;
    QPointF m_lastPanPos;
    bool m_fittedOnce = false;
    bool m_fitted = false; // fitted, and not zoomed or panned since: a resize refits
    bool m_refitQueued = false;
    bool m_finalFollowPending = false; // the run's last follow waits for the cursor to move off an item
    QElapsedTimer m_followClock;
    int m_legendCorner = 0; // kept unless another corner is clearly emptier: no jumping
};

} // namespace msts::ui
