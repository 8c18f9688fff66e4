// How the map's overlay items draw (ui/map): a simplified, clipped track looks like the full path,
// solid or dashed, at any zoom, and drawn frame by frame as it grows looks as drawn at once; a huge
// ellipse is clipped, not dropped; a marker's sprite matches its vector drawing.
#include "RunHistory.h"
#include "map/MapCoordinates.h"
#include "map/TrackOverlay.h"

#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QStyleOptionGraphicsItem>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace msts;
using namespace msts::ui;
using map::toScene;

namespace {

// The drawing the track items must look like, as the map drew them before the simplification:
// the path mapped to the device, thinned to steps of half a pixel, stroked in one polyline (or
// polygon) with the item's pen.
QImage drawReference(const QPainterPath &path, const QPen &pen, const QBrush &brush, const QTransform &world,
                     const QSize &size)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    QPolygonF device;
    const int n = path.elementCount();
    for (int k = 0; k < n; ++k) {
        const QPointF q = world.map(QPointF(path.elementAt(k).x, path.elementAt(k).y));
        if (device.isEmpty() || k == n - 1 || (q - device.constLast()).manhattanLength() >= 0.5)
            device.push_back(q);
    }
    painter.setPen(pen);
    painter.setBrush(brush);
    if (brush.style() == Qt::NoBrush)
        painter.drawPolyline(device);
    else
        painter.drawPolygon(device);
    return image;
}

QImage drawItem(QGraphicsItem &item, const QTransform &world, const QSize &size)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setWorldTransform(world);
    QStyleOptionGraphicsItem option;
    item.paint(&painter, &option, nullptr);
    return image;
}

// Pixels that differ by more than `threshold` (of 255) in any channel, and the pixels that are
// not white in either image (what was drawn).
struct ImageDifference {
    int differing = 0;
    int drawn = 0;
};

ImageDifference compareImages(const QImage &a, const QImage &b, int threshold)
{
    ImageDifference d;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y);
            const QRgb q = b.pixel(x, y);
            d.drawn += p != 0xffffffff || q != 0xffffffff;
            d.differing += std::abs(qRed(p) - qRed(q)) > threshold || std::abs(qGreen(p) - qGreen(q)) > threshold
                || std::abs(qBlue(p) - qBlue(q)) > threshold;
        }
    return d;
}

QPen trackPen(Qt::PenStyle style = Qt::SolidLine)
{
    QPen pen(QColor(200, 40, 40), style == Qt::SolidLine ? 2.0 : 1.3, Qt::SolidLine, Qt::FlatCap, Qt::BevelJoin);
    if (style != Qt::SolidLine)
        pen.setDashPattern({4.0 / 1.3, 3.0 / 1.3});
    pen.setCosmetic(true);
    return pen;
}

// The fraction of 16 x 16 tiles with ink in either image whose ink (darkness summed) differs by
// more than a third: how dashes compare, which may start a little earlier or later along the line.
double tileInkDifference(const QImage &a, const QImage &b)
{
    constexpr int tile = 16;
    int inked = 0;
    int differing = 0;
    for (int ty = 0; ty < a.height(); ty += tile)
        for (int tx = 0; tx < a.width(); tx += tile) {
            double inkA = 0.0;
            double inkB = 0.0;
            for (int y = ty; y < std::min(ty + tile, a.height()); ++y)
                for (int x = tx; x < std::min(tx + tile, a.width()); ++x) {
                    inkA += 255 - qGray(a.pixel(x, y));
                    inkB += 255 - qGray(b.pixel(x, y));
                }
            if (std::max(inkA, inkB) < 255.0)
                continue; // less than a pixel's worth
            ++inked;
            differing += std::abs(inkA - inkB) > std::max(inkA, inkB) / 3.0;
        }
    return inked > 0 ? static_cast<double>(differing) / inked : 0.0;
}

} // namespace

class TestUiMapDrawing : public QObject {
    Q_OBJECT

private slots:
    void simplifiedTrackLooksLikeTheFullPath_data();
    void simplifiedTrackLooksLikeTheFullPath();
    void appendingMatchesDrawingAtOnce();
    void hugeEllipseIsClippedNotDropped();
    void markerSpriteMatchesTheVectorMarker();
};

void TestUiMapDrawing::simplifiedTrackLooksLikeTheFullPath_data()
{
    QTest::addColumn<QString>("shape");
    QTest::addColumn<double>("pixelsPerMetre");
    QTest::addColumn<bool>("dashed");
    for (const char *shape : {"spiral", "random walk", "zigzag"})
        for (double ppm : {1.0 / 2000.0, 1.0 / 100.0, 0.2})
            for (bool dashed : {false, true})
                QTest::addRow("%s, %g px/m%s", shape, ppm, dashed ? ", dashed" : "")
                    << QString::fromLatin1(shape) << ppm << dashed;
}

void TestUiMapDrawing::simplifiedTrackLooksLikeTheFullPath()
{
    // 8192 points (RunHistory::kMaxPoints) of a track: a widening spiral (a UAV circling), a
    // random walk (a jittery estimate) and a zigzag of sharp turns. Zoomed out, in and far in
    // (most of the track off the image): the simplified, clipped drawing is the full one to the eye.
    QFETCH(QString, shape);
    QFETCH(double, pixelsPerMetre);
    QFETCH(bool, dashed);
    QRandomGenerator random(7);
    std::vector<Vec2> points;
    Vec2 walk(0.0, 0.0);
    for (int k = 0; k < RunHistory::kMaxPoints; ++k) {
        const double t = k / 8192.0;
        if (shape == QLatin1String("spiral"))
            points.emplace_back((2000.0 + 60000.0 * t) * std::cos(60.0 * t), (2000.0 + 60000.0 * t) * std::sin(60.0 * t));
        else if (shape == QLatin1String("random walk"))
            points.push_back(walk += Vec2(random.bounded(40.0) - 15.0, random.bounded(40.0) - 20.0));
        else
            points.emplace_back(10.0 * k, (k / 64) % 2 ? 3000.0 * (k % 64) / 64.0 : 3000.0 * (1.0 - (k % 64) / 64.0));
    }
    map::TrackPathItem item(map::TrackPathItem::Role::TrueTrack, 0);
    const QPen pen = trackPen(dashed ? Qt::CustomDashLine : Qt::SolidLine);
    item.setBasePen(pen);
    item.appendFrom(points);
    const QSize size(480, 360);
    const QPointF centre = toScene(points[points.size() / 2]);
    const QTransform world = QTransform::fromTranslate(-centre.x(), -centre.y())
        * QTransform::fromScale(pixelsPerMetre, pixelsPerMetre) * QTransform::fromTranslate(240.3, 180.6);

    const QImage reference = drawReference(item.path(), pen, Qt::NoBrush, world, size);
    const QImage drawn = drawItem(item, world, size);
    if (qEnvironmentVariableIsSet("MSTS_MAP_SHOT")) {
        const QString name = QStringLiteral("%1-track-%2").arg(qEnvironmentVariable("MSTS_MAP_SHOT"),
                                                               QString::fromLatin1(QTest::currentDataTag()).replace(QRegularExpression(QStringLiteral("[^a-z0-9.]+")), QStringLiteral("_")));
        reference.save(name + QStringLiteral("-reference.png"));
        drawn.save(name + QStringLiteral("-drawn.png"));
    }
    const ImageDifference d = compareImages(reference, drawn, 96);
    QVERIFY2(d.drawn > 30, qPrintable(QString::number(d.drawn)));
    if (dashed) { // the dashes fall a little earlier or later along the line: compare the ink
        const double tiles = tileInkDifference(reference, drawn);
        QVERIFY2(tiles <= 0.1, qPrintable(QStringLiteral("%1 of the tiles differ").arg(tiles)));
    } else {
        QVERIFY2(d.differing <= 0.02 * d.drawn,
                 qPrintable(QStringLiteral("%1 of %2 pixels differ").arg(d.differing).arg(d.drawn)));
    }
    QVERIFY(item.simplifiedVertexCount() > 1);
    if (shape == QLatin1String("spiral") && pixelsPerMetre < 0.01)
        QVERIFY2(item.simplifiedVertexCount() < RunHistory::kMaxPoints / 4, qPrintable(QString::number(item.simplifiedVertexCount())));
}

void TestUiMapDrawing::appendingMatchesDrawingAtOnce()
{
    // Frame by frame, the cache is extended; the result is the one of all the points at once.
    std::vector<Vec2> points;
    for (int k = 0; k < 3000; ++k)
        points.emplace_back(50.0 * k * std::cos(k / 300.0), 50.0 * k * std::sin(k / 200.0));
    const QTransform world = QTransform::fromScale(1.0 / 400.0, 1.0 / 400.0) * QTransform::fromTranslate(200.5, 150.5);
    const QSize size(400, 300);
    map::TrackPathItem atOnce(map::TrackPathItem::Role::ReceiverTrack, 0);
    atOnce.setBasePen(trackPen());
    atOnce.appendFrom(points);
    const QImage once = drawItem(atOnce, world, size);

    map::TrackPathItem growing(map::TrackPathItem::Role::ReceiverTrack, 0);
    growing.setBasePen(trackPen());
    std::vector<Vec2> part;
    for (const Vec2 &p : points) {
        part.push_back(p);
        if (part.size() % 97 == 0) {
            growing.appendFrom(part);
            drawItem(growing, world, size);
        }
    }
    growing.appendFrom(part);
    QCOMPARE(drawItem(growing, world, size), once);
    QCOMPARE(growing.simplifiedVertexCount(), atOnce.simplifiedVertexCount());
    // A pan (translation only) keeps the cache; a zoom recomputes it.
    drawItem(growing, world * QTransform::fromTranslate(-37.0, 12.0), size);
    QCOMPARE(growing.simplifiedVertexCount(), atOnce.simplifiedVertexCount());
    drawItem(growing, world * QTransform::fromScale(8.0, 8.0), size);
    QVERIFY(growing.simplifiedVertexCount() > atOnce.simplifiedVertexCount());
}

void TestUiMapDrawing::hugeEllipseIsClippedNotDropped()
{
    // A diverged filter's 3-sigma ellipse, thousands of km across, seen at 100 m per pixel: only its
    // visible part is filled and stroked, and it looks as the whole one does.
    map::CovarianceEllipseItem ellipse(0);
    QPen edge(QColor(200, 40, 40, 190), 1.2, Qt::SolidLine, Qt::FlatCap, Qt::BevelJoin);
    edge.setCosmetic(true);
    ellipse.setBasePen(edge);
    ellipse.setBrush(QColor(200, 40, 40, 38));
    ellipse.setEllipse(Vec2(0.0, 0.0), Vec2(1e12, 4e11).asDiagonal(), 3.0);
    const QSize size(400, 300);
    // The image straddles the ellipse's east end (at 3e6 m): part of it inside, part outside.
    const QTransform world = QTransform::fromTranslate(-3.0e6, 0.0) * QTransform::fromScale(0.01, 0.01)
        * QTransform::fromTranslate(200.0, 150.0);
    QElapsedTimer clock;
    clock.start();
    const QImage drawn = drawItem(ellipse, world, size);
    const qint64 ms = clock.elapsed();
    const QImage reference = drawReference(ellipse.path(), ellipse.pen(), ellipse.brush(), world, size);
    const ImageDifference d = compareImages(reference, drawn, 24);
    QVERIFY2(d.drawn > size.width() * size.height() / 4, qPrintable(QString::number(d.drawn)));
    QVERIFY2(d.differing <= d.drawn / 200, qPrintable(QStringLiteral("%1 of %2 pixels differ").arg(d.differing).arg(d.drawn)));
    QVERIFY2(ms < 50, qPrintable(QString::number(ms)));
}

void TestUiMapDrawing::markerSpriteMatchesTheVectorMarker()
{
    // On screen a marker is blitted from a sprite; at any other scale (export) it is drawn as
    // vectors. At the same place the two agree.
    const QSize size(40, 40);
    for (auto shape : {map::MarkerItem::Shape::Dot, map::MarkerItem::Shape::SmallDot, map::MarkerItem::Shape::Cross,
                       map::MarkerItem::Shape::Ring}) {
        map::MarkerItem marker(shape, QColor(30, 110, 200));
        const QImage sprite = drawItem(marker, QTransform::fromTranslate(20.0, 20.0), size);
        // A scale of 1 + 1e-9 is not a translation: the vector path, at the same pixels.
        const QImage vector = drawItem(marker, QTransform::fromScale(1.0 + 1e-9, 1.0 + 1e-9) * QTransform::fromTranslate(20.0, 20.0), size);
        const ImageDifference d = compareImages(sprite, vector, 8);
        QVERIFY(d.drawn > 20);
        QCOMPARE(d.differing, 0);
    }
}

QTEST_MAIN(TestUiMapDrawing)
#include "tst_ui_mapdrawing.moc"
