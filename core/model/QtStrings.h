#pragma once
// The core keeps its text in std::string (UTF-8) and meets Qt only at the edges (JSON, files,
// the app): one short name for the conversion there.
#include <QString>

#include <string>

namespace msts {

inline QString qs(const std::string &s) { return QString::fromStdString(s); }

} // namespace msts
