#pragma once
// The msts-studio main window: assembles the map, the panels, the charts and the run controls
// around one ScenarioDocument and one SimulationController. It owns no model logic: edits go to
// the document, runs to the controller, numbers come from the core.
#include "ScenarioDocument.h"

#include <QElapsedTimer>
#include <functional>
#include <QMainWindow>
#include <QStringList>

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;

namespace msts::ui {

class MapScene;
class MapView;
class SimulationController;
class HeadingChart;
class ErrorChart;
class SnrChart;
class ComparePanel;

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

    // Non-interactive exports (used by the menus after asking for a path, and by tests).
    bool exportMap(const QString &path, QString *error);
    bool exportRunData(const QString &folder, QString *error);
    // Shows errors in a dialog unless this is false (tests).
    void setInteractive(bool interactive) { m_interactive = interactive; }

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createActions();
    void createMenus();
    void createToolBars();
    void createDocks();
    void createStatusBar();
    void readSettings();
    void writeSettings();

    void newScenario();
    void openDialog();
    bool save();
    bool saveAsDialog();
    bool maybeSave();
    void exportMapDialog();
    void exportChartDialog(int chart);
    void exportRunDataDialog();
    void about();

    void addRecentFile(const QString &path);
    void updateRecentMenu();
    void updateTitle();
    void updateRunState();
    void updateStatus();
    void onScenarioChanged();
    void followRun();
    void showErrors(const QString &title, const QString &text);
    QString lastFolder(const QString &key) const;
    void rememberFolder(const QString &key, const QString &path);

    ScenarioDocument *m_document = nullptr;
    SimulationController *m_controller = nullptr;
    MapScene *m_mapScene = nullptr;
    MapView *m_mapView = nullptr;
    HeadingChart *m_headingChart = nullptr;
    ErrorChart *m_errorChart = nullptr;
    SnrChart *m_snrChart = nullptr;
    ComparePanel *m_comparePanel = nullptr;

    QAction *m_newAction = nullptr;
    QAction *m_openAction = nullptr;
    QAction *m_saveAction = nullptr;
    QAction *m_saveAsAction = nullptr;
    QAction *m_exportMapAction = nullptr;
    QAction *m_exportDataAction = nullptr;
    QAction *m_quitAction = nullptr;
    QAction *m_undoAction = nullptr;
    QAction *m_redoAction = nullptr;
    QAction *m_deleteAction = nullptr;
    QAction *m_selectTool = nullptr;
    QAction *m_transmitterTool = nullptr;
    QAction *m_receiverTool = nullptr;
    QAction *m_targetTool = nullptr;
    QAction *m_fitAction = nullptr;
    QAction *m_followAction = nullptr;
    QAction *m_rangeEllipsesAction = nullptr;
    QAction *m_logScaleAction = nullptr;
    QAction *m_runAction = nullptr;
    QAction *m_pauseAction = nullptr;
    QAction *m_stepAction = nullptr;
    QAction *m_resetAction = nullptr;
    QAction *m_aboutAction = nullptr;
    QMenu *m_recentMenu = nullptr;
    QMenu *m_viewMenu = nullptr;
    QComboBox *m_speedCombo = nullptr;
    QComboBox *m_sigmaCombo = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_timeLabel = nullptr;
    QLabel *m_rateLabel = nullptr;
    QLabel *m_computeLabel = nullptr;
    QLabel *m_errorLabel = nullptr;
    QLabel *m_cursorLabel = nullptr;
    std::function<void()> m_defaultDockSizes;
    QElapsedTimer m_followClock;
    QStringList m_recentFiles;
    bool m_interactive = true;
};

} // namespace msts::ui
