#pragma once
// Why a write failed, in words. QFile reports a short write (what a full disk gives a large
// write) as a success of fewer bytes with no error set, and its errorString() is then "Unknown
// error"; the system's errno, read right after the call, says "No space left on device".
#include <QByteArray>
#include <QFileDevice>
#include <QString>

namespace msts {

// The reason for a failed call on `file`: Qt's when it has one, else strerror(savedErrno) (errno
// read right after the call), else "write incomplete".
QString writeErrorText(const QFileDevice &file, int savedErrno);

// Creates (or truncates) `path` and writes `data` into it, flushed and closed. False with
// "PATH: cannot write: REASON" in `error`.
bool writeWholeFile(const QString &path, const QByteArray &data, QString &error);

// Replaces (or creates) the file `path` with `data` atomically (QSaveFile: a temporary file beside
// it, renamed over it when complete), so that a failure leaves the old file or nothing. Refuses a
// `path` that exists and is not a regular file (a folder, a FIFO, a device such as /dev/null),
// which the rename would replace. False with the reason in `reason` ("No space left on device").
bool saveFileAtomically(const QString &path, const QByteArray &data, QString &reason);

} // namespace msts
