#pragma once
#include "scenario/JsonText.h"

#include <QByteArray>

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace msts::scenariofile {

constexpr int kMaxNesting = 200;
// Bounds that keep the loader's time and memory linear in the file with a small constant
// (issue 8, point 6), far above anything a scenario holds (its longest array has 64 elements).
constexpr qsizetype kMaxContainerSize = qsizetype(1) << 20; // elements of an array, keys of an object
constexpr std::size_t kMaxListedErrors = 100;              // of each kind; the rest are counted
// Values QJsonDocument is given, in all (those of unknown keys are not counted: it never sees
// them). A scenario holds a few thousand; 30 million zeros would take it 580 MB and 2.5 s.
constexpr qsizetype kMaxValues = qsizetype(1) << 22;

using KeyList = std::span<const std::string_view>;

// The pre-scan: a strict JSON (RFC 8259) reader that only records. QJsonDocument accepts some
// things silently (duplicate keys keep the last; `.5`, `1.`, unknown escapes) and fails on numbers
// that overflow without saying which key; this scan finds them with their key paths and exact
// positions, and gives precise syntax errors.
//
// Memory stays linear in the text with a small constant: no string is kept per value. A key path
// is built only when something is reported there (PathLink, a chain on the scanner's stack), the
// numbers and duplicates reported are capped at kMaxListedErrors (the rest are counted), and a
// container of more than kMaxContainerSize elements or keys is an error that stops the scan
// before QJsonDocument would hold it. Where key paths start (for the lines of the validator's
// messages) is recorded only on request: a second scan with the paths wanted (findPositions).

struct BadNumber {
    std::string path;
    qsizetype offset = 0;
    qsizetype length = 0;
    std::string token;
};

struct DuplicateKey {
    std::string path;
    qsizetype offset = 0;
    qsizetype firstOffset = 0;
};

// One step of a key path, linked to its parent: the path's text is made only when needed.
struct PathLink {
    const PathLink *parent = nullptr; // nullptr: the document itself
    std::string_view key;             // an object member's key, when index < 0
    qsizetype index = -1;             // an array element's index

    std::string text() const
    {
        if (!parent)
            return std::string();
        const std::string up = parent->text();
        return index >= 0 ? indexPath(up, index) : childPath(up, displayKey(key));
    }
};

// The key paths findPositions looks for (each with its ancestors), and for each array among them
// the indices of the elements wanted: an array of a million elements then costs a comparison per
// element, not a path string each.
struct WantedPaths {
    std::unordered_set<std::string> paths;
    std::unordered_map<std::string, std::vector<qsizetype>> elements; // array path -> indices wanted

    void add(const std::string &path)
    {
        for (std::string p = path; paths.insert(p).second && !p.empty(); p = parentPath(p)) {
            const auto open = p.find_last_of('[');
            if (p.back() != ']' || open == std::string::npos || open + 2 >= p.size())
                continue;
            const std::string digits = p.substr(open + 1, p.size() - open - 2);
            if (digits.size() < 16 && std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
                elements[p.substr(0, open)].push_back(std::stoll(digits));
        }
    }
};


class JsonScanner {
public:
    // The keys the schema knows in the object at a path; empty when it does not check them.
    using KnownKeys = std::function<KeyList(const PathLink &object)>;

    // patch, when given, is a copy of text in which each number out of range is replaced by a
    // null of the same length (so that offsets stay valid and QJsonDocument reads the rest), as
    // is the value of a key outside knownKeys: never read, it costs QJsonDocument nothing then.
    explicit JsonScanner(const QByteArray &text, QByteArray *patch = nullptr, KnownKeys knownKeys = {})
        : m_p(text.constData()), m_n(text.size()), m_patch(patch), m_knownKeys(std::move(knownKeys))
    {
    }

    bool run();

    // Where the given key paths start (the offset of their key, or of the element), in positions.
    void findPositions(const WantedPaths &wanted);

    qsizetype errorOffset = 0;
    std::string errorMessage;
    qsizetype rootOffset = 0;
    std::vector<BadNumber> badNumbers;     // the first kMaxListedErrors
    std::vector<DuplicateKey> duplicates;  // the first kMaxListedErrors
    std::size_t unlisted = 0;              // numbers and duplicates beyond those
    std::unordered_map<std::string, qsizetype> positions; // findPositions: key path -> offset

private:
    bool fail(qsizetype at, std::string message);
    char peek() const { return m_i < m_n ? m_p[m_i] : '\0'; }
    bool atEnd() const { return m_i >= m_n; }

    template <typename Finding>
    void record(std::vector<Finding> &list, Finding finding)
    {
        if (list.size() < kMaxListedErrors)
            list.push_back(std::move(finding));
        else
            ++unlisted;
    }

    void skipWhitespace();

    // Where the document ends, for "unexpected end" errors: just after the last non-blank text.
    qsizetype endOfText() const;

    std::string describeAt(qsizetype at) const;

    // The text of a child's path when its parent's is wanted and the child too, else nullptr.
    // Only the second scan (findPositions) wants paths. wantedIndices: the parent array's entry
    // of WantedPaths::elements, nullptr when none of its elements is wanted.
    const std::string *wantedChild(const std::string *parentText, const PathLink &child, std::string &storage,
                                   const std::vector<qsizetype> *wantedIndices = nullptr) const;

    // A container too large for any scenario: the scan stops (QJsonDocument would need gigabytes).
    bool tooLarge(const PathLink &link, qsizetype at, const char *container, const char *parts);

    // Past a value the first scan has checked, without checking it again: findPositions wants
    // nothing inside it (one pass over the bytes, strings skipped with their escapes).
    void skipCheckedValue();

    // text: the value's key path when findPositions wants it, else nullptr.
    bool value(const PathLink &link, const std::string *text, int depth);

    // Replaces text[from, to) by a null and blanks in the patch.
    void patchNull(qsizetype from, qsizetype to);

    bool object(const PathLink &link, const std::string *text, int depth);

    bool array(const PathLink &link, const std::string *text, int depth);

    static int hexDigit(char c);

    // Four hex digits after "\u" at m_i + 2; -1 if malformed.
    int hex4(qsizetype at) const;

    static void appendUtf8(std::string &out, char32_t cp);

    // The length of a valid UTF-8 sequence (2-4 bytes) at m_i, or 0.
    qsizetype utf8Length() const;

    // A string at m_i (on its opening quote); its decoded text goes to out when given.
    bool string(std::string *out);

    bool isDigit(qsizetype at) const { return at < m_n && m_p[at] >= '0' && m_p[at] <= '9'; }

    bool number(const PathLink &link);

    bool word();

    const char *m_p;
    qsizetype m_n;
    QByteArray *m_patch = nullptr;
    KnownKeys m_knownKeys;
    int m_unreadDepth = 0;   // > 0 inside the value of an unknown key
    qsizetype m_values = 0;  // values counted against kMaxValues
    const WantedPaths *m_wanted = nullptr; // findPositions
    qsizetype m_i = 0;
};

} // namespace msts::scenariofile
