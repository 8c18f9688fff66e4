#pragma once
// Building the rows of tidy CSV output (FORMATS.md): fields quoted as RFC 4180 asks, numbers in
// their shortest round-trip form, a number that is not finite as an empty cell. Shared by the
// run writer and the Monte Carlo writer.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace msts {

// text as one CSV field: quoted, with its quotes doubled, when it holds a comma, a quote or a
// line break.
inline std::string csvField(const std::string &text)
{
    if (text.find_first_of(",\"\r\n") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

// The cells of one column written empty because the value was not finite.
struct NonFiniteColumn {
    std::string column; // "FILE.COLUMN", the file without ".csv": "decisions.cost", "summary.mean_nees"
    std::int64_t cells = 0;
};

// The columns of `header` (a CSV header line) with at least one emptied cell, named "FILE.COLUMN",
// in the header's order; emptiedByColumn as CsvRow counts it. Appended to `columns`.
inline void appendNonFiniteColumns(const char *file, const char *header,
                                   const std::vector<std::int64_t> &emptiedByColumn,
                                   std::vector<NonFiniteColumn> &columns)
{
    std::size_t index = 0;
    std::string column;
    for (const char *c = header; *c; ++c) {
        if (*c != ',' && *c != '\n') {
            column += *c;
            continue;
        }
        if (index < emptiedByColumn.size() && emptiedByColumn[index] > 0)
            columns.push_back({std::string(file) + "." + column, emptiedByColumn[index]});
        ++index;
        column.clear();
    }
}

// Appends one row to `out`, field by field.
class CsvRow {
public:
    enum class NonFinite {
        Empty, // an empty cell, as in every output a user reads
        Exact, // as std::to_chars writes it ("inf", "nan"): the shard files, which must round-trip
    };
    // emptiedByColumn (optional) counts the numbers written as empty cells, by column index (the
    // row's first cell is column 0): the writer names the columns from its header, so that run.json
    // can say which column lost its values. It grows as needed.
    explicit CsvRow(std::string &out, std::vector<std::int64_t> *emptiedByColumn = nullptr,
                    NonFinite nonFinite = NonFinite::Empty)
        : m_out(out), m_emptied(emptiedByColumn), m_nonFinite(nonFinite)
    {
    }

    CsvRow &integer(long long value)
    {
        separate();
        char text[24];
        const auto result = std::to_chars(text, text + sizeof text, value);
        m_out.append(text, static_cast<std::size_t>(result.ptr - text));
        return *this;
    }
    CsvRow &number(double value)
    {
        separate();
        if (!std::isfinite(value) && m_nonFinite == NonFinite::Empty) {
            if (m_emptied) {
                const std::size_t column = m_cells - 1;
                if (m_emptied->size() <= column)
                    m_emptied->resize(column + 1, 0);
                ++(*m_emptied)[column];
            }
            return *this;
        }
        char text[32];
        const auto result = std::to_chars(text, text + sizeof text, value);
        m_out.append(text, static_cast<std::size_t>(result.ptr - text));
        return *this;
    }
    CsvRow &field(const std::string &csvText) // already quoted as needed (csvField)
    {
        separate();
        m_out += csvText;
        return *this;
    }
    CsvRow &empty(int cells = 1)
    {
        for (int c = 0; c < cells; ++c)
            separate();
        return *this;
    }
    void end() { m_out += '\n'; }

private:
    void separate()
    {
        if (m_cells > 0)
            m_out += ',';
        ++m_cells;
    }
    std::string &m_out;
    std::vector<std::int64_t> *m_emptied;
    NonFinite m_nonFinite;
    std::size_t m_cells = 0; // cells begun so far; the current one is m_cells - 1

};

} // namespace msts
