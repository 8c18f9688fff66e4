#pragma once
// The main window's scenario files: New, Open, Open Recent, Save and Save As, the question
// before unsaved changes are dropped, and drops of a scenario file on the window. It loads and
// saves through the core's scenario I/O and hands the result to the ScenarioDocument; what went
// wrong is reported through failed() (the window shows it), what went right through
// statusMessage().
#include <QObject>
#include <QString>
#include <QStringList>

class QAction;
class QMenu;
class QWidget;

namespace msts {
struct Scenario;
}

namespace msts::ui {
class ScenarioDocument;
}

namespace msts::ui::window {

class ScenarioFiles : public QObject {
    Q_OBJECT

public:
    // `dialogParent`: the window the file dialogs and questions belong to.
    ScenarioFiles(ScenarioDocument *document, QWidget *dialogParent);

    // The paper's scenario, shipped in the resources, named "untitled": what a new document is.
    static Scenario defaultScenario();

    // Loads a scenario file; on failure reports its errors and keeps the current scenario.
    bool openFile(const QString &path);
    bool saveTo(const QString &path);
    // Asks whether to save unsaved changes: false when the user cancels (or saving failed).
    bool maybeSave();
    // Not interactive (tests): never asks, unsaved changes are dropped.
    void setInteractive(bool interactive) { m_interactive = interactive; }

    QAction *newAction() const { return m_newAction; }
    QAction *openAction() const { return m_openAction; }
    QAction *saveAction() const { return m_saveAction; }
    QAction *saveAsAction() const { return m_saveAsAction; }
    QMenu *recentMenu() const { return m_recentMenu; }

    // The recent files, in QSettings.
    void readSettings();
    void writeSettings() const;

signals:
    void opened(); // a new or opened scenario replaced the document's: the map fits it
    void statusMessage(const QString &message, int timeoutMs);
    void failed(const QString &title, const QString &text);

private:
    void newScenario();
    void openDialog();
    bool save();
    bool saveAsDialog();
    void addRecentFile(const QString &path);
    void updateRecentMenu();

    ScenarioDocument *m_document;
    QWidget *m_dialogParent;
    QAction *m_newAction = nullptr;
    QAction *m_openAction = nullptr;
    QAction *m_saveAction = nullptr;
    QAction *m_saveAsAction = nullptr;
    QMenu *m_recentMenu = nullptr;
    QStringList m_recentFiles;
    bool m_interactive = true;
};

} // namespace msts::ui::window
