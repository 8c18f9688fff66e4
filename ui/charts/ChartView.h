#pragma once
// The charts' common base: a QChartView with a time axis (bottom), one value axis (left; linear or
// logarithmic), hover tooltips and PNG/SVG export, drawing "lines" (one per UAV, per channel, per
// policy). A line is drawn as one or more QLineSeries, its "pieces":
//  - Qt Charts cannot leave a gap in a series (it drops NaN points and joins their neighbours), so
//    a gap (a heading wrapping at +-180 deg, an excluded channel) starts a new piece;
//  - Qt Charts lays out a whole series again on every change (~3 us a point), so a line is also cut
//    every kPieceSize points: appending to a running line then re-lays out its last piece only.
// Painting, per frame, is what a live chart costs: every piece is drawn from a cached pixmap of
// itself (QGraphicsItem::DeviceCoordinateCache), redrawn only when its points or the axes change,
// so that a frame strokes just the pieces that grew; and the pens have square caps (Qt Charts
// strokes a solid series segment by segment, and a round cap costs a Bezier fan at both ends of
// every one), which at these widths look the same. Exports paint without the caches (vectors).
// Only a line's first piece has a legend entry. For display a line keeps at most two points (the
// lowest and the highest, in time order) per 1/kBuckets of the time axis, so that a line never
// has more points than the screen can show; spikes survive, and a run of up to kBuckets steps
// over the axis keeps every point.
#include <QChartView>
#include <QGraphicsObject>
#include <QHash>
#include <QList>
#include <QPointF>
#include <QPointer>
#include <QScatterSeries>
#include <QSize>
#include <QString>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

class QAbstractAxis;
class QAreaSeries;
class QGraphicsItem;
class QGraphicsLineItem;
class QMouseEvent;
class QLineSeries;
class QValueAxis;

namespace msts::ui {

// The extent of the values a chart shows (finite values only).
struct ValueExtent {
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
    double minPositive = std::numeric_limits<double>::infinity();

    void include(double v)
    {
        if (!std::isfinite(v))
            return;
        min = std::min(min, v);
        max = std::max(max, v);
        if (v > 0.0)
            minPositive = std::min(minPositive, v);
    }
    template <typename Values> void includeAll(const Values &values)
    {
        for (double v : values)
            include(v);
    }
    bool isEmpty() const { return !(min <= max); }
};

// How the value axis follows the data.
enum class ValueFit {
    Fixed,    // set once with setFixedValueRange (headings: -180..180)
    FromZero, // 0 .. a nice number above the maximum (error norms)
    Around,   // nice numbers below the minimum and above the maximum (SNR)
};

class ChartView : public QChartView {
    Q_OBJECT

public:
    static constexpr int kBuckets = 1024;
    static constexpr int kPieceSize = 128;
    static constexpr int kMaxPieces = 512; // past this many gaps, a line is joined across gaps
    // Pieces created with a line, empty, for it to grow into: adding a series to a chart lays the
    // whole chart out again (and repaints all of it), taking a spare only changes its points.
    static constexpr int kSparePieces = 2 * kBuckets / kPieceSize + 2;
    static constexpr int kMaxLogDecades = 6;

    explicit ChartView(QWidget *parent = nullptr);
    ~ChartView() override;

    // Renders the chart at `size` (pixels) into a PNG or SVG file, written atomically (QSaveFile);
    // the view itself is left as it was. False with `error` set when the file cannot be written.
    bool exportPng(const QString &path, QSize size, QString *error = nullptr);
    bool exportSvg(const QString &path, QSize size, QString *error = nullptr);
    // Paints the chart laid out at `size` on `painter` (for composite figures); with plotLeft, the
    // plot area's left edge moved right to x = plotLeft if it lies left of it.
    void renderTo(QPainter &painter, QSize size, double plotLeft = 0.0);
    // The plot area when the chart is laid out at `size` (the view is left as it was): stacked
    // charts can then be given plots of the same height and the same left edge.
    QRectF plotAreaAt(QSize size);

    // --- What is drawn (for tests and for the tooltips). ---
    int lineCount() const { return static_cast<int>(m_lines.size()); }
    QString lineName(int line) const;
    // Every point of the line, in order, over all its pieces (the point a piece repeats from the
    // previous one to stay joined is listed once).
    QList<QPointF> linePoints(int line) const;
    int linePieceCount(int line) const;
    QList<QLineSeries *> lineSeries(int line) const;
    int marksCount() const { return static_cast<int>(m_marks.size()); }
    QString marksName(int marks) const;
    QList<QPointF> marksPoints(int marks) const;
    bool marksInLegend(int marks) const;
    // What hovering `series` at `point` shows: the line's name, the time and the value of the point
    // of the series nearest in time. Empty for a series that is not one of this chart's.
    QString toolTipText(const QLineSeries *series, const QPointF &point) const;

    QValueAxis *timeAxis() const { return m_timeAxis; }
    QAbstractAxis *valueAxis() const { return m_valueAxis; }
    bool isLogScale() const { return m_log; }
    // How often the lines were rebuilt from scratch (appending does not count).
    int rebuildCount() const { return m_rebuilds; }

    // The replay cursor: a vertical line at `timeS` over the plot; empty: none. Never exported.
    void setCursorTime(std::optional<double> timeS);
    std::optional<double> cursorTime() const { return m_cursorTimeS; }
    bool isCursorShown() const;
    // The time under a point of the view inside the plot area; empty outside it.
    std::optional<double> timeAt(const QPoint &viewPoint) const;

  signals:
    // A left click on the plot area, at this time: a replay may show it.
    void timeClicked(double timeS);

  protected:
    void mousePressEvent(QMouseEvent *event) override;

    struct LineStyle {
        QString name;
        QColor color;
        Qt::PenStyle penStyle = Qt::SolidLine;
        double width = 1.6;
        QString quantity; // in the tooltip: "heading", "position error"
        QString unit;     // "deg", "m"
        int decimals = 1;
        bool inLegend = true; // false: a line the title explains (the bounds beside several targets)
    };

    void setTitles(const QString &title, const QString &valueTitle);
    int addLine(const LineStyle &style);
    void removeAllLines();
    void clearLines(); // keeps the lines, drops every point (and every piece but the first)
    // Appends to a line; points must come in increasing time. A non-finite y is a gap.
    void appendPoint(int line, double x, double y);
    void breakLine(int line); // the next point starts a new piece
    void flushLines();        // hands the changed pieces to Qt Charts: one replace() each
    void noteRebuild() { ++m_rebuilds; }

    // Marks: a few points drawn as dots over the lines, for events such as the step a target's
    // track was lost; in the legend (as `name`) only while they hold a point (their series is
    // added to the chart then: a legend entry made visible later is not laid out).
    int addMarks(const QString &name, const QColor &color);
    // Replaces the marks' points (y as the value axis draws it: see plotted()).
    void setMarks(int marks, const QList<QPointF> &points);

    // A shaded band [low, high] across the time axis, named in the legend; empty: none.
    void setBand(std::optional<std::pair<double, double>> lowHigh, const QString &name = {});

    // [0, maxS] s. True when the display buckets changed: the caller must append every point again.
    bool setTimeRange(double maxS);
    void setFixedValueRange(double lo, double hi, double tickInterval);
    // Swaps the value axis for a QLogValueAxis (or back) and re-attaches every piece, emptied: the
    // caller appends every point again (values are clamped differently).
    void setValueAxisLog(bool log);
    // Fits the value axis to `extent`. True when the log axis's floor moved: the points drawn at
    // the floor (clamped) must be appended again.
    bool fitValueAxis(const ValueExtent &extent, ValueFit fit);

    // The value as drawn: on a log axis, clamped to the axis floor (a log axis cannot show 0).
    double plotted(double y) const;
    // The time ticks and the value axis's title to the plot area's size (a narrow or short dock).
    void fitToPlotArea();
    int timeTickTarget() const;

  private:
    struct Line {
        LineStyle style;
        std::vector<QLineSeries *> pieces; // in use, in order
        std::vector<QLineSeries *> spares; // empty, attached, out of the legend
        QList<QPointF> committed; // the last piece's points of closed buckets
        bool breakPending = false;
        bool dirty = false;
        // The open display bucket.
        long long bucket = -1;
        QPointF low, high;
        int bucketPoints = 0;
    };
    QLineSeries *addPiece(int line);   // the next piece: a spare, or a new series
    QLineSeries *createSeries(int line, bool inLegend);
    void commitBucket(Line &line);
    void closePiece(int line, bool joined);
    void styleAxis(QAbstractAxis *axis, const QString &title);
    void showHover(const QLineSeries *series, const QPointF &point, bool state);
    // Caches every piece's drawing (on screen), or not (exports).
    void setPieceCaching(bool cached);
    void placeCursor();
    void placeBand();
    void reattachBand(); // after the value axis was swapped

    QValueAxis *m_timeAxis = nullptr;
    QAbstractAxis *m_valueAxis = nullptr;
    QString m_valueTitle;
    bool m_log = false;
    double m_logFloor = 1.0;
    double m_timeMaxS = 0.0;
    double m_bucketWidthS = 0.0;
    std::vector<Line> m_lines;
    struct Marks {
        QString name;
        QColor color;
        QScatterSeries *series = nullptr; // owned by the chart; only while there are points
    };
    std::vector<Marks> m_marks;
    QHash<const QLineSeries *, int> m_lineOfSeries;
    // The item Qt Charts draws each series with (not public API: found as the item addSeries()
    // adds; a series whose item is not found is drawn uncached, as before).
    // Guarded: Qt Charts owns the items and may replace them.
    QHash<const QLineSeries *, QPointer<QGraphicsObject>> m_itemOfSeries;
    int m_rebuilds = 0;
    std::optional<double> m_cursorTimeS;
    QGraphicsLineItem *m_cursor = nullptr; // owned by the chart; created at the first cursor
    bool m_rendering = false;              // in renderTo(): the cursor stays hidden
    QAreaSeries *m_band = nullptr;         // owned by the chart; created at the first band
    QLineSeries *m_bandUpper = nullptr;
    QLineSeries *m_bandLower = nullptr;
    std::optional<std::pair<double, double>> m_bandRange;
};

} // namespace msts::ui
