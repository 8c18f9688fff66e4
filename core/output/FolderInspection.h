#pragma once
// What an existing folder holds and whether msts wrote it: an output folder is replaced, and its
// old contents deleted, only when every entry is one msts writes (AtomicFolder.h has the rules).
#include "output/OutputKinds.h"

#include <QByteArray>
#include <QString>

#include <vector>

#include <sys/types.h>

namespace msts::output_detail {

// A path as the system calls take it.
QByteArray enc(const QString &path);

// strerror(error), for messages.
QString systemError(int error);

struct Entry {
    QString name;
    mode_t mode = 0;
};

// The entries of a folder (not . and ..), not following symbolic links, sorted by name.
bool listEntries(const QString &path, std::vector<Entry> &entries, int &error);

// True for a file name `kind` writes: its run.json or one of its files.
bool writesFile(const OutputKind &kind, const QString &name);

enum class Verdict { Absent, Replaceable, InTheWay, Unreadable };

struct Inspection {
    Verdict verdict = Verdict::Absent;
    QString why;                // for InTheWay and Unreadable
    std::vector<QString> files; // a Replaceable folder's entries
};

// Whether `path` may be replaced by an output of one of `kinds` (AtomicFolder.h has the rules).
Inspection inspect(const QString &path, const std::vector<const OutputKind *> &kinds);

// Removes `files` from `dir`, then `dir` itself, which must then be empty: nothing but what was
// found and recognised is deleted. False with errno in `error` on the first failure.
bool removeFilesAndFolder(const QString &dir, const std::vector<QString> &files, int &error);

} // namespace msts::output_detail
