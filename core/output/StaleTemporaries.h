#pragma once
// The owner file of an unpublished temporary folder, which lets a later msts process recognise
// and remove the temporary folder a killed one left behind (AtomicFolder::removeStaleTemporaries).
#include <QByteArray>
#include <QtGlobal>

namespace msts::output_detail {

// When this process started using AtomicFolder: a stale temporary folder must be older.
qint64 processStartMs();

// The owner file's text (AtomicFolder::kOwnerFile): this process's pid, host and start.
QByteArray ownerText();

} // namespace msts::output_detail
