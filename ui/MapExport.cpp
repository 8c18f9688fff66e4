#include "MapExport.h"

#include "map/MapView.h"

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>

namespace msts::ui {

bool writeMapImage(MapView *view, const QString &path, const QSize &size, QString *error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, file.errorString());
        return false;
    }
    const QRectF target(QPointF(0, 0), QSizeF(size));
    if (path.endsWith(QStringLiteral(".svg"), Qt::CaseInsensitive)) {
        QSvgGenerator generator;
        generator.setOutputDevice(&file);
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
        if (!image.save(&file, "PNG")) {
            file.cancelWriting();
            if (error)
                *error = QStringLiteral("%1: cannot encode the PNG image").arg(path);
            return false;
        }
    }
    if (!file.commit()) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

} // namespace msts::ui
