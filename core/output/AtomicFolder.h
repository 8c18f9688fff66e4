#pragma once
// An output folder published atomically, as every command's output is (FORMATS.md "Run output").
//
// The files are written into a temporary folder beside the target (same parent,
// ".NAME.tmp-XXXXXX", holding an owner file ".msts-owner" with our pid, host and start time until
// it is published) and commit() puts it in place in one step: renameat2(RENAME_NOREPLACE) when the
// target is absent, renameat2(RENAME_EXCHANGE) when it exists (the old contents then sit at the
// temporary name and are deleted). Where renameat2 is unsupported (EINVAL, ENOSYS) the old folder
// is renamed aside (".NAME.old-XXXXXX/old") and the new one renamed in, with the old one put back
// if that fails.
//
// An existing target is replaced only when it provably is an earlier output of a kind given to the
// constructor (OutputKinds.h), or an empty folder: a real folder (not a symbolic link) whose
// run.json is a regular file holding a JSON object with that kind's "format" and "version", and
// whose every other entry is a regular file with a name that kind writes. Anything else (another
// file, a subfolder, a symbolic link, a run.json that does not parse or names another format or
// version) is in the way: the folder is left untouched and the error names what is in it.
//
// preflight() checks all this before any work, and that the temporary folder can be made beside
// the target (for a parent that does not exist yet: that the nearest existing ancestor is
// writable). create() and preflight() also remove the stale temporary folders of earlier msts
// processes in the same parent (a SIGKILLed run's): only ".*.tmp-XXXXXX" folders owned by this
// user whose owner file names this host, a process that is no longer alive and a start before
// ours, and that hold nothing but the owner file and files msts writes.
//
// Folders are created with mode 0777 & ~umask, files with 0666 & ~umask. Without a successful
// commit() (a failure, discard() or destruction) the temporary folder is removed and nothing is
// left behind.
#include "output/OutputKinds.h"

#include <QString>

#include <string>
#include <vector>

namespace msts {

class AtomicFolder {
public:
    // targetDir: the folder to publish (made absolute and clean); replaceable: the kinds of earlier
    // output it may replace.
    AtomicFolder(const std::string &targetDir, std::vector<const OutputKind *> replaceable);
    ~AtomicFolder();
    AtomicFolder(const AtomicFolder &) = delete;
    AtomicFolder &operator=(const AtomicFolder &) = delete;

    static const char *const kMarkerFile; // "run.json"
    static const char *const kOwnerFile;  // ".msts-owner", in a temporary folder only

    // False (with errorString(), and inTheWay() true unless the target could not even be examined)
    // when the target's name is unusable or the target exists and may not be replaced. Touches
    // nothing.
    bool checkTarget();
    // Before a long computation: checkTarget(), the stale temporary folders removed, and a probe
    // that the temporary folder can be created here (created and removed again).
    bool preflight();
    // checkTarget(), then creates the parents and the temporary folder. False on failure.
    bool create();
    bool isCreated() const { return !m_temp.isEmpty(); }
    // A path inside the temporary folder (valid between create() and commit()).
    QString filePath(const QString &name) const;
    // Publishes the temporary folder as the target. True when it was published (warning() then
    // says if the old contents could not be deleted); false when it was not (errorString(); the
    // temporary folder is gone and the old target, if any, is in place).
    bool commit();
    // Removes the temporary folder now.
    void discard();

    const QString &target() const { return m_target; } // absolute, clean
    const std::string &errorString() const { return m_error; }
    // The last failure was a target in the way (a usage error: exit code 2), not a system failure.
    bool inTheWay() const { return m_inTheWay; }
    bool published() const { return m_published; }
    const std::string &warning() const { return m_warning; }

    // The process's umask, read without changing it (/proc/self/status; umask() as a fallback).
    static unsigned currentUmask();
    // Removes the stale temporary folders of earlier msts processes in `parent` (see above);
    // returns how many.
    static int removeStaleTemporaries(const QString &parent);
    // For tests: publish with the two-rename scheme, as where renameat2 is unsupported.
    static void useRenameFallbackForTesting(bool on);

private:
    bool fail(const QString &message, bool inTheWay = false);
    bool makeParents();
    bool makeTemporary();
    bool exchangeInto();
    bool renameAside();
    void deleteOldContents(const QString &path);

    QString m_target;
    QString m_parent;
    QString m_name;
    std::vector<const OutputKind *> m_kinds;
    QString m_temp; // the temporary folder, empty when there is none
    std::string m_error;
    std::string m_warning;
    bool m_inTheWay = false;
    bool m_published = false;
};

} // namespace msts
