#include "ChartExport.h"

#include "model/WriteError.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>

namespace msts::ui {
namespace {

constexpr int kMaxSide = 16384;

QString tr(const char *text)
{
    return QCoreApplication::translate("msts::ui::ChartExport", text);
}

bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

bool validSize(const QString &path, QSize size, QString *error)
{
    if (size.isEmpty() || size.width() > kMaxSide || size.height() > kMaxSide)
        return fail(error, tr("Cannot export %1: invalid size %2 x %3 pixels.").arg(path).arg(size.width()).arg(size.height()));
    return true;
}

bool writeAtomically(const QString &path, const QByteArray &data, QString *error)
{
    QString reason;
    return saveFileAtomically(path, data, reason) || fail(error, tr("Cannot write %1: %2").arg(path, reason));
}

} // namespace

bool exportFigurePng(const QString &path, QSize size, const FigurePainter &paint, QString *error)
{
    if (!validSize(path, size, error))
        return false;
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setRenderHint(QPainter::TextAntialiasing);
        paint(painter, size);
    }
    QByteArray data;
    QBuffer buffer(&data);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG"))
        return fail(error, tr("Cannot export %1: PNG encoding failed.").arg(path));
    buffer.close();
    return writeAtomically(path, data, error);
}

bool exportFigureSvg(const QString &path, QSize size, const FigurePainter &paint, const QString &title, QString *error)
{
    if (!validSize(path, size, error))
        return false;
    QByteArray data;
    QBuffer buffer(&data);
    buffer.open(QIODevice::WriteOnly);
    {
        QSvgGenerator generator;
        generator.setOutputDevice(&buffer);
        generator.setSize(size);
        generator.setViewBox(QRect(QPoint(0, 0), size));
        generator.setResolution(96); // CSS pixels: width and height in the file match `size`
        generator.setTitle(title);
        generator.setDescription(tr("Multistatic Tracking Studio"));
        QPainter painter;
        if (!painter.begin(&generator))
            return fail(error, tr("Cannot export %1: the SVG generator could not start.").arg(path));
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setRenderHint(QPainter::TextAntialiasing);
        painter.fillRect(QRect(QPoint(0, 0), size), Qt::white);
        paint(painter, size);
        painter.end();
    }
    buffer.close();
    return writeAtomically(path, data, error);
}

} // namespace msts::ui
