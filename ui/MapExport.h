#pragma once
// The map view written to a PNG or SVG file (by the extension), atomically.
#include <QSize>
#include <QString>

namespace msts::ui {

class MapView;

bool writeMapImage(MapView *view, const QString &path, const QSize &size, QString *error);

} // namespace msts::ui
