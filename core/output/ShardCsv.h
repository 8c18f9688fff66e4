#pragma once
// A Monte Carlo shard's CSV files (MonteCarloWriter.h) read back for `msts merge`: streamed, so
// that memory holds a record and not a file, and refused where no genuine shard wrote them.
#include <QByteArray>
#include <QFile>
#include <QString>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace msts::output_detail {

// An RFC 4180 reader that streams a file: `\n` record ends (a `\r\n` is accepted too), quoted
// fields with doubled quotes.
class CsvReader {
public:
    bool open(const QString &path, std::string &error)
    {
        m_path = path.toStdString();
        m_file.setFileName(path);
        if (!m_file.open(QIODevice::ReadOnly)) {
            error = QStringLiteral("%1: cannot read: %2").arg(path, m_file.errorString()).toStdString();
            return false;
        }
        return true;
    }

    // The next record; false at the end or on malformed text (then error() is set).
    bool next(std::vector<std::string> &fields)
    {
        fields.clear();
        char c = 0;
        if (!get(c))
            return false;
        m_recordLine = m_line;
        std::string field;
        bool quoted = false;
        bool wasQuoted = false;
        do {
            if (quoted) {
                if (c == '"') {
                    if (peek() == '"') {
                        field += '"';
                        get(c);
                    } else {
                        quoted = false;
                    }
                } else {
                    if (c == '\n')
                        ++m_line;
                    field += c;
                }
                continue;
            }
            if (c == '"' && field.empty() && !wasQuoted) {
                quoted = wasQuoted = true;
            } else if (c == ',') {
                fields.push_back(std::move(field));
                field.clear();
                wasQuoted = false;
            } else if (c == '\n' || (c == '\r' && peek() == '\n')) {
                if (c == '\r')
                    get(c);
                ++m_line;
                fields.push_back(std::move(field));
                return true;
            } else if (wasQuoted) {
                m_error = where() + "text after a closing quote";
                return false;
            } else {
                field += c;
            }
        } while (get(c));
        if (quoted) {
            m_error = where() + "unterminated quoted field";
            return false;
        }
        fields.push_back(std::move(field)); // a last record without a line end
        return true;
    }

    // "FILE:LINE: " of the record last read.
    std::string where() const { return m_path + ":" + std::to_string(m_recordLine) + ": "; }
    const std::string &error() const { return m_error; }

private:
    bool fill()
    {
        if (m_pos < m_buffer.size())
            return true;
        m_buffer = m_file.read(1 << 20);
        m_pos = 0;
        return !m_buffer.isEmpty();
    }
    bool get(char &c)
    {
        if (!fill())
            return false;
        c = m_buffer[m_pos++];
        return true;
    }
    int peek()
    {
        return fill() ? static_cast<unsigned char>(m_buffer[m_pos]) : -1;
    }

    std::string m_path;
    QFile m_file;
    QByteArray m_buffer;
    qsizetype m_pos = 0;
    int m_line = 1;
    int m_recordLine = 1;
    std::string m_error;
};

// The whole of `text` as a number, as std::to_chars wrote it; false for anything else.
bool parseExact(const std::string &text, double &value);
bool parseExact(const std::string &text, long long &value);

// The values separated by commas, as a header line holds them.
std::string joined(const std::vector<std::string> &values);

// Opens a shard file and checks its header.
bool openShardFile(CsvReader &reader, const QString &path, const char *header, std::string &error);

// The next row of a shard file, which must exist and have 8 fields.
bool nextShardRow(CsvReader &reader, std::vector<std::string> &fields, std::string &error);

// After the last expected row: nothing more.
bool atShardFileEnd(CsvReader &reader, std::string &error);

// The records of a shard file after its header, counted without keeping them; false with the
// reader's error if the file is malformed.
bool countRecords(const QString &path, const char *header, std::int64_t &count, std::string &error);

// The rule for one value column of a shard file (ShardCsv.cpp says which values are possible).
struct ColumnRule {
    int field; // in the row
    const char *name;
    bool (*possible)(double);
    const char *rule;
};
extern const ColumnRule kBlocksColumns[4]; // blocks.csv's four sums
extern const ColumnRule kRunsColumns[4];   // runs.csv's three means and compute_us_sum

// "COLUMN: RULE (got TEXT)" for the first value of a row no shard writes, else empty.
std::string impossibleValue(const ColumnRule (&rules)[4], const double (&values)[4], const std::vector<std::string> &fields);

} // namespace msts::output_detail
