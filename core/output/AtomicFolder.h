#pragma once
// An output folder published atomically, as every command's output is (FORMATS.md "Run output"):
// the files are written into a temporary folder beside the target (same parent,
// ".NAME.tmp-XXXXXX") and commit() renames it into place. If the target already exists it is
// replaced: it is first renamed aside (".NAME.old-XXXXXX"), the new folder is renamed into place,
// then the old one is deleted (if the second rename fails the old folder is put back). To keep a
// typo in --out from deleting unrelated data, only an empty folder or an earlier output folder
// (one holding the marker file, run.json) is replaced; anything else is an error. Without a
// successful commit() (a failure, discard() or destruction) the temporary folder is removed and
// nothing is left behind.
#include <QString>

#include <memory>
#include <string>

class QTemporaryDir;

namespace msts {

class AtomicFolder {
public:
    // targetDir: the folder to publish (made absolute and clean); markerFile: the file that marks
    // a folder this one may replace.
    explicit AtomicFolder(const std::string &targetDir, const QString &markerFile = QStringLiteral("run.json"));
    ~AtomicFolder();
    AtomicFolder(const AtomicFolder &) = delete;
    AtomicFolder &operator=(const AtomicFolder &) = delete;

    // False (with errorString()) when the target's name is unusable or the target exists and may
    // not be replaced. Touches nothing: for a check before a long computation.
    bool checkTarget();
    // checkTarget(), then creates the parents and the temporary folder. False on failure.
    bool create();
    bool isCreated() const;
    // A path inside the temporary folder (valid between create() and commit()).
    QString filePath(const QString &name) const;
    // Publishes the temporary folder as the target. False on failure (then nothing is left behind).
    bool commit();
    // Removes the temporary folder now.
    void discard();

    const QString &target() const { return m_target; } // absolute, clean
    const std::string &errorString() const { return m_error; }

private:
    bool fail(const QString &message);

    QString m_target;
    QString m_parent;
    QString m_name;
    QString m_marker;
    std::unique_ptr<QTemporaryDir> m_temp;
    std::string m_error;
};

} // namespace msts
