#include "InformationOverlay.h"

#include "MapCoordinates.h"
#include "MapStyle.h"
#include "RunHistory.h"

#include <QFontMetricsF>
#include <QGraphicsLineItem>
#include <QGraphicsScene>
#include <QLinearGradient>
#include <QPainter>
#include <QPen>
#include <QtConcurrent>

#include <algorithm>
#include <array>
#include <cmath>

namespace msts::ui::map {

QColor heatColor(double t)
{
    // Viridis at five stops, linearly between them: ordered in lightness, readable in grey.
    static const std::array<QColor, 5> stops{QColor(0x44, 0x01, 0x54), QColor(0x3B, 0x52, 0x8B),
                                             QColor(0x21, 0x91, 0x8C), QColor(0x5E, 0xC9, 0x62),
                                             QColor(0xFD, 0xE7, 0x25)};
    if (!std::isfinite(t))
        return QColor(Qt::transparent);
    const double x = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(x), stops.size() - 2);
    const double f = x - static_cast<double>(i);
    const QColor &a = stops[i];
    const QColor &b = stops[i + 1];
    return QColor::fromRgbF(a.redF() + f * (b.redF() - a.redF()), a.greenF() + f * (b.greenF() - a.greenF()),
                            a.blueF() + f * (b.blueF() - a.blueF()));
}

void drawHeatMapBar(QPainter *painter, const QRectF &viewport, const InformationMap &map, const QString &receiver)
{
    if (map.values.empty())
        return;
    painter->save();
    QFont font = painter->font();
    font.setPointSizeF(font.pointSizeF() * 0.9);
    painter->setFont(font);
    const QFontMetricsF metrics(font);
    const QString title = QObject::tr("ln det J with %1 here").arg(receiver);
    const double barHeight = std::min(180.0, viewport.height() * 0.4);
    const QString high = QString::number(map.maxValue, 'f', 1);
    const QString low = QString::number(map.minValue, 'f', 1);
    const double labelWidth = std::max(metrics.horizontalAdvance(high), metrics.horizontalAdvance(low));
    const double width = std::max(metrics.horizontalAdvance(title), 14.0 + 6.0 + labelWidth) + 16.0;
    const double height = metrics.height() + 6.0 + barHeight + 12.0;
    const QRectF box(viewport.right() - width - 12.0, viewport.bottom() - height - 48.0, width, height);
    painter->setPen(QColor(0xC8, 0xC8, 0xC8));
    painter->setBrush(QColor(255, 255, 255, 225));
    painter->drawRoundedRect(box, 4.0, 4.0);
    painter->setPen(QColor(0x33, 0x33, 0x33));
    painter->drawText(QPointF(box.left() + 8.0, box.top() + 4.0 + metrics.ascent()), title);
    const QRectF bar(box.left() + 8.0, box.top() + metrics.height() + 8.0, 14.0, barHeight);
    QLinearGradient ramp(bar.bottomLeft(), bar.topLeft());
    for (int k = 0; k <= 8; ++k)
        ramp.setColorAt(k / 8.0, heatColor(k / 8.0));
    painter->setPen(Qt::NoPen);
    painter->setBrush(ramp);
    painter->drawRect(bar);
    painter->setPen(QColor(0x33, 0x33, 0x33));
    painter->drawText(QPointF(bar.right() + 6.0, bar.top() + metrics.ascent() * 0.8), high);
    painter->drawText(QPointF(bar.right() + 6.0, bar.bottom()), low);
    painter->restore();
}

HeatMapItem::HeatMapItem()
{
    setZValue(-10.0); // under the tracks, the ellipses and the platforms
    setOpacity(0.55);
    setVisible(false);
}

void HeatMapItem::setMap(const InformationMap &map)
{
    prepareGeometryChange();
    if (map.cells <= 0 || map.values.empty()) {
        m_image = QImage();
        m_rect = QRectF();
        setVisible(false);
        return;
    }
    const int n = map.cells;
    m_image = QImage(n, n, QImage::Format_ARGB32);
    const double span = map.maxValue - map.minValue;
    for (int row = 0; row < n; ++row)
        for (int column = 0; column < n; ++column) {
            const double v = map.at(column, row);
            const double t = span > 0.0 ? (v - map.minValue) / span : 0.5;
            m_image.setPixelColor(column, n - 1 - row, heatColor(t)); // image row 0 is the northmost
        }
    const Vec2 southWest = map.firstCellM - Vec2::Constant(0.5 * map.cellM);
    const double side = n * map.cellM;
    m_rect = QRectF(toScene(southWest + Vec2(0.0, side)), QSizeF(side, side)); // top-left is north-west
    setVisible(true);
}

void HeatMapItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    if (m_image.isNull())
        return;
    painter->setRenderHint(QPainter::SmoothPixmapTransform, true); // a smooth field, not tiles
    painter->drawImage(m_rect, m_image);
}

InformationOverlay::InformationOverlay(QGraphicsScene *scene, const RunHistory *history, QObject *parent)
    : QObject(parent), m_scene(scene), m_history(history)
{
    m_heat = new HeatMapItem;
    m_scene->addItem(m_heat);
    m_interval.setSingleShot(true);
    m_interval.setInterval(kMinIntervalMs);
    connect(&m_interval, &QTimer::timeout, this, [this] {
        if (m_pending && !m_watcher.isRunning()) // a slow map is let finish, never replaced
            startHeatMap();
    });
    connect(&m_watcher, &QFutureWatcher<InformationMap>::finished, this, &InformationOverlay::heatMapReady);
}

InformationOverlay::~InformationOverlay() { m_watcher.waitForFinished(); }

void InformationOverlay::setScenario(const Scenario &scenario)
{
    m_scenario = scenario;
    ++m_generation;
    refresh();
}

QString InformationOverlay::receiverName() const
{
    const int n = static_cast<int>(m_scenario.receivers.size());
    return n == 0
               ? QString()
               : QString::fromStdString(m_scenario.receivers[m_receiver >= 0 && m_receiver < n ? m_receiver : 0].name);
}

void InformationOverlay::setReceiver(int receiver)
{
    if (receiver == m_receiver)
        return;
    m_receiver = receiver;
    refresh();
}

void InformationOverlay::setHeatMapShown(bool shown)
{
    if (shown == m_heatShown)
        return;
    m_heatShown = shown;
    if (!shown) {
        m_map = InformationMap{};
        m_heat->setMap(m_map);
        emit heatMapChanged();
    }
    refresh();
}

void InformationOverlay::setGeometryShown(bool shown)
{
    if (shown == m_geometryShown)
        return;
    m_geometryShown = shown;
    updateGeometry();
}

void InformationOverlay::refresh()
{
    updateGeometry();
    if (!m_heatShown)
        return;
    m_pending = true;
    if (!m_watcher.isRunning() && !m_interval.isActive())
        startHeatMap();
}

void InformationOverlay::startHeatMap()
{
    m_pending = false;
    if (!m_history || m_history->isEmpty())
        return;
    const StepRecord record = m_history->shown();
    const int receivers = static_cast<int>(m_scenario.receivers.size());
    const int receiver = m_receiver >= 0 && m_receiver < receivers ? m_receiver : 0;
    const InformationMapSpec spec = defaultInformationMapSpec(record, receiver, kCells);
    m_startedGeneration = m_generation;
    m_watcher.setFuture(
        QtConcurrent::run([scenario = m_scenario, record, spec] { return informationMap(scenario, record, spec); }));
    m_interval.start();
}

void InformationOverlay::heatMapReady()
{
    if (!m_heatShown)
        return;
    if (m_startedGeneration == m_generation) { // not a map of a scenario edited since
        m_map = m_watcher.result();
        ++m_computed;
    } else {
        m_map = InformationMap{};
    }
    m_heat->setMap(m_map);
    emit heatMapChanged();
    if (m_pending && !m_interval.isActive())
        startHeatMap();
}

QGraphicsLineItem *InformationOverlay::lineAt(std::size_t index)
{
    while (m_lines.size() <= index) {
        auto *line = new QGraphicsLineItem;
        line->setZValue(-2.0); // under the tracks and the platforms, over the heat map
        m_scene->addItem(line);
        m_lines.push_back(line);
    }
    return m_lines[index];
}

void InformationOverlay::updateGeometry()
{
    std::size_t used = 0;
    const bool ok = m_geometryShown && m_history && !m_history->isEmpty();
    if (ok) {
        const StepRecord &record = m_history->shown();
        const std::size_t M = m_scenario.transmitters.size();
        const std::size_t N = m_scenario.receivers.size();
        const std::size_t T = std::min(m_scenario.targets.size(), record.tracks.size());
        const bool shaped = record.platforms.size() == M + N;
        for (std::size_t t = 0; shaped && t < T; ++t) {
            const QPointF target = toScene(positionOf(record.tracks[t].truth));
            for (std::size_t j = 0; j < M; ++j) {
                QPen illumination(style::transmitter(), 1.2, Qt::DashLine);
                illumination.setCosmetic(true);
                QGraphicsLineItem *line = lineAt(used++);
                line->setPen(illumination);
                line->setLine(QLineF(toScene(record.platforms[j].positionM), target));
                for (std::size_t i = 0; i < N; ++i) {
                    const std::size_t c = (t * M + j) * N + i;
                    const bool measured = c < record.measurements.size() && record.measurements[c].ok;
                    // 1 px at 0 dB to 8 px at 70 dB and above: the wide lines carry the track.
                    const double width =
                        measured ? std::clamp(1.0 + record.measurements[c].snrDb / 10.0, 1.0, 8.0) : 1.0;
                    QColor colour = measured ? style::receiverColor(static_cast<int>(i)) : QColor(0x9E, 0x9E, 0x9E);
                    colour.setAlpha(170);
                    QPen echo(colour, width, measured ? Qt::SolidLine : Qt::DotLine, Qt::RoundCap);
                    echo.setCosmetic(true);
                    QGraphicsLineItem *toReceiver = lineAt(used++);
                    toReceiver->setPen(echo);
                    toReceiver->setLine(QLineF(target, toScene(record.platforms[M + i].positionM)));
                    toReceiver->setToolTip(measured ? tr("%1 → %2: SNR %3 dB")
                                                          .arg(QString::fromStdString(m_scenario.transmitters[j].name),
                                                               QString::fromStdString(m_scenario.receivers[i].name))
                                                          .arg(record.measurements[c].snrDb, 0, 'f', 1)
                                                    : tr("%1 → %2: excluded")
                                                          .arg(QString::fromStdString(m_scenario.transmitters[j].name),
                                                               QString::fromStdString(m_scenario.receivers[i].name)));
                }
            }
        }
    }
    for (std::size_t k = 0; k < m_lines.size(); ++k)
        m_lines[k]->setVisible(k < used);
}

} // namespace msts::ui::map
