#include "MapExport.h"

#include "map/MapView.h"
#include "model/WriteError.h"

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>

namespace msts::ui {

bool writeMapImage(MapView *view, const QString &path, const QSize &size, QString *error)
{
    // Rendered in memory, then written at once: a failure leaves the old file (or none).
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    const QRectF target(QPointF(0, 0), QSizeF(size));
    if (path.endsWith(QStringLiteral(".svg"), Qt::CaseInsensitive)) {
        QSvgGenerator generator;
        generator.setOutputDevice(&buffer);
        generator.setSize(size);
        generator.setViewBox(target);
        generator.setTitle(QStringLiteral("MSTS map"));
        QPainter painter(&generator);
        view->renderMap(&painter, target);
    } else {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        {
            QPainter painter(&image);
            painter.setRenderHint(QPainter::Antialiasing);
            view->renderMap(&painter, target);
        }
        if (!image.save(&buffer, "PNG")) {
            if (error)
                *error = QStringLiteral("%1: cannot encode the PNG image").arg(path);
            return false;
        }
    }
    buffer.close();
    QString reason;
    if (!saveFileAtomically(path, bytes, reason)) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, reason);
        return false;
    }
    return true;
}

} // namespace msts::ui
