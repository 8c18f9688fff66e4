#pragma once
// Text for the scenario file's messages and key paths: numbers in shortest form, JSON quoting,
// key paths (a.b[2].c), values as messages show them, and the edit distance behind "did you mean".
#include <QJsonValue>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace msts::scenariofile {

constexpr std::size_t kMaxSuggestLength = 64; // "did you mean" only for keys this short
constexpr std::size_t kMaxEchoedKey = 64;     // longer keys are shortened in messages

// Shortest round-trip form, with a compact exponent: 1e6, 1e-5, 113.13708498984761.
std::string shortestNumber(double v);

// A JSON number token: integral values as plain digits (1500, 10000000000), others shortest.
std::string jsonNumber(double v);

std::string jsonQuoted(std::string_view s);

std::string childPath(const std::string &parent, std::string_view key);

std::string indexPath(const std::string &parent, qsizetype index);

// The path one level up: "a.b[2].c" -> "a.b[2]" -> "a.b" -> "a" -> "".
std::string parentPath(const std::string &path);

// True when path is base or lies inside it.
bool isWithin(const std::string &path, const std::string &base);

std::string truncated(std::string s);

// How a value appears in messages: -3, true, "mia", [1, 2, 3], null.
std::string describe(const QJsonValue &v);

// Edit distance counting a swap of neighbours as one edit (optimal string alignment), for
// strings of at most kMaxSuggestLength bytes (longer ones: nullopt, so that a megabyte key costs
// nothing). Three rows on the stack, rows i - 2, i - 1 and i, reused round-robin.
std::optional<std::size_t> editDistance(std::string_view a, std::string_view b);

// A key as it appears in key paths and messages: keys longer than kMaxEchoedKey bytes keep their
// first 60 bytes (whole UTF-8 characters) and say how long they are, so that a megabyte key does
// not make a megabyte message. The pre-scan and the validator both name keys this way.
std::string displayKey(std::string_view key);

std::string joinNames(const std::vector<std::string> &names);

} // namespace msts::scenariofile
