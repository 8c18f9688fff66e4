#pragma once
// The msts-studio main window: assembles the map, the panels, the charts and the run controls
// around one ScenarioDocument and one SimulationController. It owns no model logic: edits go to
// the document, runs to the controller, numbers come from the core. Each part of the window has
// its own class in window/: the scenario files, the exports, the run controls, the map tools and
// the status bar; this class lays them out in menus, tool bars and docks.
#include "ScenarioDocument.h"

#include <QByteArray>
#include <QMainWindow>
#include <QString>

#include <functional>

class QAction;
class QMenu;
class QToolBar;

namespace msts::ui {

class MapScene;
class MapView;
class SimulationController;
class HeadingChart;
class ErrorChart;
class RunDataExport;
class SnrChart;
class ComparePanel;
class ChartView;

namespace panels {
class StepInspector;
}

namespace window {
class ExportActions;
class InformationActions;
class MapTools;
class ReplayControls;
class RunControls;
class RunStatusBar;
class ScenarioFiles;
} // namespace window

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    // Loads a scenario file; on failure shows its errors and keeps the current scenario.
    bool openFile(const QString &path);
    bool saveTo(const QString &path);

    ScenarioDocument *document() { return m_document; }
    SimulationController *controller() { return m_controller; }
    MapView *mapView() { return m_mapView; }
    MapScene *mapScene() { return m_mapScene; }
    HeadingChart *headingChart() { return m_headingChart; }
    ErrorChart *errorChart() { return m_errorChart; }
    SnrChart *snrChart() { return m_snrChart; }
    window::ReplayControls *replayControls() { return m_replay; }
    window::InformationActions *informationActions() { return m_information; }
    panels::StepInspector *stepInspector() { return m_stepInspector; }

    // Non-interactive exports (used by the menus after asking for a path, and by tests).
    bool exportMap(const QString &path, QString *error);
    // Starts writing the run so far into `folder` on a worker thread and returns at once (false
    // while another export runs); the result comes as runDataExport()->finished() and in the
    // status bar (or a message box when it failed).
    bool exportRunData(const QString &folder);
    RunDataExport *runDataExport() const;
    // Shows errors in a dialog unless this is false (tests).
    void setInteractive(bool interactive);

protected:
    void closeEvent(QCloseEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createActions();
    void createMenus();
    void createToolBars();
    void createDocks();
    void readSettings();
    void writeSettings();

    void about();
    void resetLayout();
    void updateTitle();
    void onScenarioChanged();
    void onRunProgressed();
    void showStatus(const QString &message, int timeoutMs);
    void showErrors(const QString &title, const QString &text);

    ScenarioDocument *m_document = nullptr;
    SimulationController *m_controller = nullptr;
    MapScene *m_mapScene = nullptr;
    MapView *m_mapView = nullptr;
    HeadingChart *m_headingChart = nullptr;
    ErrorChart *m_errorChart = nullptr;
    SnrChart *m_snrChart = nullptr;
    ComparePanel *m_comparePanel = nullptr;
    panels::StepInspector *m_stepInspector = nullptr;

    window::ScenarioFiles *m_files = nullptr;
    window::ExportActions *m_exports = nullptr;
    window::RunControls *m_runControls = nullptr;
    window::MapTools *m_mapTools = nullptr;
    window::RunStatusBar *m_status = nullptr;
    window::ReplayControls *m_replay = nullptr;
    window::InformationActions *m_information = nullptr;

    QAction *m_quitAction = nullptr;
    QAction *m_undoAction = nullptr;
    QAction *m_redoAction = nullptr;
    QAction *m_deleteAction = nullptr;
    QAction *m_logScaleAction = nullptr;
    QAction *m_aboutAction = nullptr;
    QAction *m_shortcutsAction = nullptr;
    QAction *m_resetLayoutAction = nullptr;
    QByteArray m_defaultLayout; // the docks and toolbars as built, for View > Reset Layout
    QMenu *m_viewMenu = nullptr;
    QToolBar *m_runBar = nullptr;
    std::function<void()> m_defaultDockSizes;
    bool m_interactive = true;
};

} // namespace msts::ui
