#pragma once
// The main window's exports: the map as PNG or SVG, a chart as PNG or SVG, and the run so far as
// a run folder of CSV files (FORMATS.md "Run output"). The run folder is written by a
// RunDataExport on a worker thread, with a progress dialog that can cancel it; the window stays
// responsive meanwhile. Results are reported through statusMessage() and failed().
#include <QObject>
#include <QString>

#include <utility>
#include <vector>

class QAction;
class QMenu;
class QProgressDialog;
class QWidget;

namespace msts::ui {
class MapView;
class RunChartView;
class RunDataExport;
class ScenarioDocument;
class SimulationController;
} // namespace msts::ui

namespace msts::ui::window {

class ExportActions : public QObject {
    Q_OBJECT

public:
    struct Sources {
        ScenarioDocument *document = nullptr;      // the scenario re-run for the run data
        SimulationController *controller = nullptr; // the step the run has reached
        MapView *mapView = nullptr;
        // The charts the "Export Chart" menu offers, with their menu names.
        std::vector<std::pair<QString, RunChartView *>> charts;
    };
    ExportActions(const Sources &sources, QWidget *dialogParent);
    ~ExportActions() override;

    // Non-interactive exports (used after asking for a path, and by tests).
    bool exportMap(const QString &path, QString *error);
    // Starts writing the run up to the step shown (all of it when nothing has run) into `folder`
    // on a worker thread and returns at once; runDataExport() reports progress and the result.
    // False while an export is running.
    bool exportRunData(const QString &folder);
    RunDataExport *runDataExport() const { return m_runData; }
    // Not interactive (tests): no progress dialog.
    void setInteractive(bool interactive) { m_interactive = interactive; }

    QAction *exportMapAction() const { return m_exportMapAction; }
    QMenu *exportChartMenu() const { return m_chartMenu; }
    QAction *exportRunDataAction() const { return m_exportDataAction; }

signals:
    void statusMessage(const QString &message, int timeoutMs);
    void failed(const QString &title, const QString &text);

private:
    QString exportFolder() const; // where the export dialogs start
    void exportMapDialog();
    void exportChartDialog(RunChartView *chart);
    void exportRunDataDialog();
    void showProgress();
    void onRunDataFinished(bool ok, const QString &folder, const QString &error);

    Sources m_sources;
    QWidget *m_dialogParent;
    RunDataExport *m_runData = nullptr;
    QProgressDialog *m_progress = nullptr;
    QAction *m_exportMapAction = nullptr;
    QAction *m_exportDataAction = nullptr;
    QMenu *m_chartMenu = nullptr;
    bool m_interactive = true;
};

} // namespace msts::ui::window
