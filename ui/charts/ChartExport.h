#pragma once
// Writing a figure to PNG or SVG, atomically: the picture is rendered into memory first (a QImage,
// or an SVG document in a QBuffer), then written through a QSaveFile and committed, so a failed
// export never leaves a truncated file behind. Used by every chart and by composite figures.
#include <QSize>
#include <QString>

#include <functional>

class QPainter;

namespace msts::ui {

// Paints the figure on `painter` within (0, 0, size).
using FigurePainter = std::function<void(QPainter &painter, QSize size)>;

// False, with `error` naming the file, when the size is invalid or the file cannot be written.
bool exportFigurePng(const QString &path, QSize size, const FigurePainter &paint, QString *error);
bool exportFigureSvg(const QString &path, QSize size, const FigurePainter &paint, const QString &title, QString *error);

} // namespace msts::ui
