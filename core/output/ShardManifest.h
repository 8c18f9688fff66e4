#pragma once
// What a genuine shard's run.json can hold (issue 8, point 7): `msts merge` allocates by its
// counts, so each is checked against sane bounds here and, before anything sized by it is
// allocated, against the rows the shard's files hold (MonteCarloMerger::add).
#include <QByteArray>
#include <QJsonObject>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace msts::output_detail {

// "FILE:LINE" of a key of run.json ("FILE" when the key is absent).
std::string keyWhere(const std::string &file, const QByteArray &text, const std::vector<std::string_view> &path);

// A count of run.json: a JSON integer in [lo, hi], else an error naming the file, the key's line,
// the key and the value.
bool readCount(const QJsonObject &object, const QByteArray &text, const std::string &file,
               const std::vector<std::string_view> &path, std::int64_t lo, std::int64_t hi, std::int64_t &out,
               std::string &error);

// policies of run.json: 1 or more distinct registered names (so at most as many as are registered).
bool readPolicies(const QJsonObject &run, const QByteArray &text, const std::string &file,
                  std::vector<std::string> &out, std::string &error);

} // namespace msts::output_detail
