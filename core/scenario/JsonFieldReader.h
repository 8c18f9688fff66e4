#pragma once
// Reads typed values out of a JSON document, each issue naming its key path: numbers in a range,
// integers, booleans, strings, one of a list of names, fixed-length number arrays, and unknown keys
// with a "did you mean" for near misses. The scenario reader builds on it.
#include "model/Geometry.h"
#include "scenario/JsonScanner.h"
#include "scenario/JsonText.h"
#include "scenario/ScenarioSchema.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace msts::scenariofile {

// One problem found, with the key path it is about.
struct Issue {
    std::string path;
    std::string message;
    std::vector<std::string> related; // other key paths the issue depends on (for --set attribution)
};

class JsonFieldReader {
  public:
    std::vector<Issue> issues; // the first kMaxListedErrors
    std::size_t unlisted = 0;  // issues beyond those, only counted

  protected:
    void error(std::string path, std::string message, std::vector<std::string> related = {});
    // True when further issues are only counted (a document of a million unknown keys would
    // otherwise keep a million messages, and compute a million suggestions).
    bool full() const { return issues.size() >= kMaxListedErrors; }
    static std::optional<QJsonValue> member(const QJsonObject &o, std::string_view key);
    void checkKeys(const QJsonObject &o, const std::string &path, KeyList allowed);
    static std::string joinKeys(KeyList keys);
    std::optional<QJsonObject> section(const QJsonObject &root, std::string_view key);
    // A finite JSON number; an error naming path otherwise.
    bool number(const QJsonValue &v, const std::string &path, double &out);
    bool checkedNumber(const QJsonValue &v, const std::string &path, const Range &range, double &out);
    // Absent keys keep the default; present ones must be valid (never silently replaced).
    bool readNumber(const QJsonObject &o, const std::string &path, std::string_view key, const Range &range,
                    double &out);
    bool readNumber(const QJsonObject &o, const std::string &path, const FieldSchema &f, double &out);
    bool readInteger(const QJsonObject &o, const std::string &path, const FieldSchema &f, int &out);
    bool readInteger(const QJsonObject &o, const std::string &path, std::string_view key, const Range &range, int &out);
    bool readBool(const QJsonObject &o, const std::string &path, std::string_view key, bool &out);
    bool readString(const QJsonObject &o, const std::string &path, std::string_view key, std::string &out);
    bool readChoice(const QJsonObject &o, const std::string &path, std::string_view key, KeyList choices,
                    std::string &out);
    // An array of exactly N numbers, each in range; out changes only when all are valid.
    template <int N>
    bool numberArray(const QJsonValue &v, const std::string &path, const Range &range, Eigen::Matrix<double, N, 1> &out,
                     const char *what)
    {
        if (!v.isArray() || v.toArray().size() != N) {
            error(path, std::string("must be an array of ") + std::to_string(N) + " numbers" + what + " (got " +
                            describe(v) + ")");
            return false;
        }
        const QJsonArray a = v.toArray();
        Eigen::Matrix<double, N, 1> value;
        bool ok = true;
        for (int i = 0; i < N; ++i)
            ok = checkedNumber(a.at(i), indexPath(path, i), range, value(i)) && ok;
        if (ok)
            out = value;
        return ok;
    }
    bool readVec2(const QJsonObject &o, const std::string &path, const FieldSchema &f, Vec2 &out, bool required);
    bool readVec4(const QJsonObject &o, const std::string &path, const FieldSchema &f, Vec4 &out);
    bool readVec2(const QJsonObject &o, const std::string &path, std::string_view key, const Range &range, Vec2 &out,
                  bool required);
    bool readVec4(const QJsonObject &o, const std::string &path, std::string_view key, const Range &range, Vec4 &out);
};

} // namespace msts::scenariofile
