#pragma once
// The trajectories of one run as a figure (the paper's Figs. 3, 6, 9), drawn by the app's own map
// code: an offscreen MapView on a MapScene showing the run's RunHistory (TrackOverlay: the true
// and estimated target tracks, each UAV's track with a dot every 300 s and a cross at its start,
// the platforms where the run left them), fitted to the tracks, with the grid, rulers, scale bar,
// north arrow and legend of MapRenderer, under a title line. Needs a QApplication (widgets).
#include "RunHistory.h"
#include "model/Scenario.h"

#include <QSize>
#include <QString>

class QPainter;

namespace msts::ui {

// Paints the figure over (0, 0, size) pixels, laid out as a view of size / scale logical pixels
// (so that text and symbols have their on-screen proportions at any resolution).
void paintTrajectoryFigure(QPainter &painter, QSize size, double scale, const Scenario &scenario,
                           const RunHistory &history, const QString &title);

} // namespace msts::ui
