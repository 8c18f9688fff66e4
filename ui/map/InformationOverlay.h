#pragma once
// The map's information overlays, each toggled from the View menu: (a) a heat map of where one
// more receiver (the selected UAV, moved there) would add most information at the step shown
// (core InformationMap: sum_t w_t ln det(P^-1 + Phi)), computed on a worker at most a few times a
// second so that the view keeps its frame rate, drawn under everything with a colour bar; and (b)
// the bistatic geometry of the step shown: transmitter -> target -> receiver lines, each
// receiver's line as wide as its channel's SNR.
#include "model/Scenario.h"
#include "sim/InformationMap.h"

#include <QFutureWatcher>
#include <QGraphicsItem>
#include <QImage>
#include <QObject>
#include <QTimer>

#include <vector>

class QGraphicsLineItem;
class QGraphicsScene;
class QPainter;

namespace msts::ui {
class RunHistory;
}

namespace msts::ui::map {

// The heat map's image over the grid's extent, in scene coordinates.
class HeatMapItem : public QGraphicsItem {
  public:
    HeatMapItem();
    void setMap(const InformationMap &map); // an empty map hides the item
    QRectF boundingRect() const override { return m_rect; }
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

  private:
    QImage m_image;
    QRectF m_rect;
};

// The heat map's colour for t in [0, 1] (low to high information), a perceptually ordered ramp.
QColor heatColor(double t);

// The heat map's colour bar at the viewport's right edge (viewport pixels): the ramp, the values
// at its ends and what they are.
void drawHeatMapBar(QPainter *painter, const QRectF &viewport, const InformationMap &map, const QString &receiver);

class InformationOverlay : public QObject {
    Q_OBJECT

  public:
    static constexpr int kMinIntervalMs = 250; // at most 4 heat maps a second
    static constexpr int kCells = 64;

    InformationOverlay(QGraphicsScene *scene, const RunHistory *history, QObject *parent = nullptr);
    ~InformationOverlay() override; // waits for a heat map in progress (a few ms)

    void setScenario(const Scenario &scenario);
    // The receiver the heat map moves (the selected UAV); out of range: the first.
    void setReceiver(int receiver);
    int receiver() const { return m_receiver; }

    void setHeatMapShown(bool shown);
    bool heatMapShown() const { return m_heatShown; }
    void setGeometryShown(bool shown);
    bool geometryShown() const { return m_geometryShown; }

    // The step shown changed (new data, a replay, a reset): the geometry at once, the heat map
    // when the worker is free and the interval has passed.
    void refresh();

    const InformationMap &heatMap() const { return m_map; }
    QString receiverName() const;
    int heatMapsComputed() const { return m_computed; }
    bool isComputing() const { return m_watcher.isRunning(); }

  signals:
    void heatMapChanged(); // the colour bar's range changed: the view repaints its foreground

  private:
    void startHeatMap();
    void heatMapReady();
    void updateGeometry();
    QGraphicsLineItem *lineAt(std::size_t index);

    QGraphicsScene *m_scene;
    const RunHistory *m_history;
    Scenario m_scenario;
    int m_receiver = 0;
    bool m_heatShown = false;
    bool m_geometryShown = false;
    bool m_pending = false; // the step shown changed since the last heat map began
    int m_generation = 0;   // of the scenario: a heat map of an older one is dropped
    int m_startedGeneration = 0;
    int m_computed = 0;
    InformationMap m_map;
    HeatMapItem *m_heat = nullptr;
    std::vector<QGraphicsLineItem *> m_lines;
    QFutureWatcher<InformationMap> m_watcher;
    QTimer m_interval;
};

} // namespace msts::ui::map
