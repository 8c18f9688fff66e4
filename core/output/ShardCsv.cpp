#include "output/ShardCsv.h"

#include <charconv>
#include <cmath>

namespace msts::output_detail {
namespace {

// Which values a genuine shard can write (MonteCarloWriter.h). Every sum and mean in blocks.csv
// and runs.csv is of terms that are never negative: squared errors, NEES (Ekf::nees is |L^-1 e|^2
// or, for a P that lost definiteness, a quotient by eigenvalues floored above 0) and
// [J^-1]_00 + [J^-1]_11 written as pcrlb_pos_m squared. Such a sum is >= 0, or +inf when a
// diverged run's error overflows, or nan when a diverged filter's arithmetic produced one
// (inf - inf); the writer records both exactly. So only a negative value (-inf included) is
// impossible there. compute_us_sum adds measured durations: always finite and >= 0.
bool possibleSum(double v) { return !(v < 0.0); }
bool possibleComputeTime(double v) { return std::isfinite(v) && v >= 0.0; }

constexpr const char *kSumRule = "must be >= 0, inf or nan (a sum or mean of squares or of NEES values)";

} // namespace

constexpr ColumnRule kBlocksColumns[4] = {{4, "sum_pos_err_sq_m2", possibleSum, kSumRule},
                                          {5, "sum_vel_err_sq_m2ps2", possibleSum, kSumRule},
                                          {6, "sum_nees", possibleSum, kSumRule},
                                          {7, "sum_pcrlb_pos_sq_m2", possibleSum, kSumRule}};
constexpr ColumnRule kRunsColumns[4] = {{3, "pos_mse_m2", possibleSum, kSumRule},
                                        {4, "vel_mse_m2ps2", possibleSum, kSumRule},
                                        {5, "mean_nees", possibleSum, kSumRule},
                                        {7, "compute_us_sum", possibleComputeTime, "must be a finite number >= 0"}};

bool parseExact(const std::string &text, double &value)
{
    const char *end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    return !text.empty() && result.ec == std::errc{} && result.ptr == end;
}

bool parseExact(const std::string &text, long long &value)
{
    const char *end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    return !text.empty() && result.ec == std::errc{} && result.ptr == end;
}

std::string joined(const std::vector<std::string> &values)
{
    std::string out;
    for (const std::string &v : values)
        out += (out.empty() ? "" : ",") + v;
    return out;
}

bool openShardFile(CsvReader &reader, const QString &path, const char *header, std::string &error)
{
    if (!reader.open(path, error))
        return false;
    std::vector<std::string> fields;
    std::string expected = header;
    expected.pop_back(); // the '\n'
    if (!reader.next(fields) || joined(fields) != expected) {
        error = path.toStdString() + ":1: expected the header " + expected;
        return false;
    }
    return true;
}

bool nextShardRow(CsvReader &reader, std::vector<std::string> &fields, std::string &error)
{
    if (!reader.next(fields)) {
        error = reader.error().empty() ? reader.where() + "the file ends early (it is truncated)" : reader.error();
        return false;
    }
    if (fields.size() != 8) {
        error = reader.where() + "expected 8 fields, got " + std::to_string(fields.size());
        return false;
    }
    return true;
}

bool atShardFileEnd(CsvReader &reader, std::string &error)
{
    std::vector<std::string> fields;
    if (reader.next(fields)) {
        error = reader.where() + "more rows than the shard's blocks hold";
        return false;
    }
    if (!reader.error().empty()) {
        error = reader.error();
        return false;
    }
    return true;
}

bool countRecords(const QString &path, const char *header, std::int64_t &count, std::string &error)
{
    CsvReader reader;
    if (!openShardFile(reader, path, header, error))
        return false;
    std::vector<std::string> fields;
    count = 0;
    while (reader.next(fields))
        ++count;
    if (!reader.error().empty()) {
        error = reader.error();
        return false;
    }
    return true;
}

std::string impossibleValue(const ColumnRule (&rules)[4], const double (&values)[4], const std::vector<std::string> &fields)
{
    for (int c = 0; c < 4; ++c)
        if (!rules[c].possible(values[c]))
            return std::string(rules[c].name) + ": " + rules[c].rule + " (got " + fields[rules[c].field] + ")";
    return {};
}

} // namespace msts::output_detail
