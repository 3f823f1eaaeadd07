/// \file reference_table.cpp
/// Implementation of reference_table.hpp on top of fast-cpp-csv-parser.
#include "reference_table.hpp"

#include <libfccp/csv.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace wcbsmpm::tables {
namespace {

/// CSV dialect of the reference tables: ',' separated, no quoting, '#' comments.
template <unsigned N>
using TableReader = io::CSVReader<N, io::trim_chars<' ', '\t'>, io::no_quote_escape<','>,
                                  io::throw_on_overflow, io::single_line_comment<'#'>>;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw std::runtime_error(path + ": " + what);
}

/// Parses one cell completely as a finite double (fccp alone would read "" as 0).
double to_double(const std::string& path, unsigned line, const char* cell, const char* column) {
    const char* begin = (cell != nullptr && *cell == '+') ? cell + 1 : cell;
    const char* end = begin == nullptr ? nullptr : begin + std::char_traits<char>::length(begin);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(begin, end, v);
    if (begin == end || ec != std::errc{} || ptr != end || !std::isfinite(v))
        fail(path, "line " + std::to_string(line) + ", column " + column + ": '" +
                       (cell ? cell : "") + "' is not a finite number");
    return v;
}

/// Checks that t has at least one value and is strictly increasing.
void check_abscissa(const std::string& path, const std::vector<double>& t) {
    if (t.empty()) fail(path, "no data rows");
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]))
            fail(path, "abscissa not strictly increasing at data row " + std::to_string(i + 1));
}

/// File name without directories and extension.
std::string stem(const std::string& path) {
    const auto slash = path.find_last_of('/');
    std::string s = slash == std::string::npos ? path : path.substr(slash + 1);
    const auto dot = s.find_last_of('.');
    return dot == std::string::npos ? s : s.substr(0, dot);
}

/// One numeric column; with allow_none, an empty cell or "nan" reads as NaN.
std::vector<double> read_numeric_column(const std::string& path, const std::string& column, bool allow_none) {
    std::vector<double> values;
    try {
        TableReader<1> in(path);
        in.read_header(io::ignore_extra_column, column);
        char* cell = nullptr;
        while (in.read_row(cell)) {
            const bool none = cell == nullptr || *cell == '\0' || std::string_view(cell) == "nan";
            values.push_back(allow_none && none ? std::numeric_limits<double>::quiet_NaN()
                                                : to_double(path, in.get_file_line(), cell, column.c_str()));
        }
    } catch (const io::error::base& e) {
        fail(path, e.what());
    }
    if (values.empty()) fail(path, "no data rows");
    return values;
}

}  // namespace

std::vector<double> read_column(const std::string& path, const std::string& column) {
    return read_numeric_column(path, column, false);
}

std::vector<double> read_column_or_nan(const std::string& path, const std::string& column) {
    return read_numeric_column(path, column, true);
}

std::vector<std::string> read_header(const std::string& path) {
    std::vector<std::string> names;
    try {
        io::LineReader in(path);
        const char* line = nullptr;
        while ((line = in.next_line()) != nullptr && line[0] == '#') {
        }
        if (line == nullptr) fail(path, "no header row");
        const std::string_view header(line);
        std::size_t begin = 0;
        while (begin <= header.size()) {
            const std::size_t end = std::min(header.find(',', begin), header.size());
            std::string_view name = header.substr(begin, end - begin);
            while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.remove_prefix(1);
            while (!name.empty() && (name.back() == ' ' || name.back() == '\t' || name.back() == '\r'))
                name.remove_suffix(1);
            names.emplace_back(name);
            begin = end + 1;
        }
    } catch (const io::error::base& e) {
        fail(path, e.what());
    }
    return names;
}

bool has_column(const std::string& path, const std::string& column) {
    try {
        TableReader<1> in(path);
        in.read_header(io::ignore_extra_column, column);
        return true;
    } catch (const io::error::missing_column_in_header&) {
        return false;
    } catch (const io::error::base& e) {
        fail(path, e.what());
    }
}

std::vector<std::string> read_text_column(const std::string& path, const std::string& column) {
    std::vector<std::string> values;
    try {
        TableReader<1> in(path);
        in.read_header(io::ignore_extra_column, column);
        char* cell = nullptr;
        while (in.read_row(cell)) values.emplace_back(cell != nullptr ? cell : "");
    } catch (const io::error::base& e) {
        fail(path, e.what());
    }
    return values;
}

ReferenceSeries read_two_column_table(const std::string& path, const std::string& x_column,
                                      const std::string& y_column) {
    ReferenceSeries s{stem(path) + ":" + y_column, {}, {}};
    try {
        TableReader<2> in(path);
        in.read_header(io::ignore_extra_column, x_column, y_column);
        char* x = nullptr;
        char* y = nullptr;
        while (in.read_row(x, y)) {
            s.t_star.push_back(to_double(path, in.get_file_line(), x, x_column.c_str()));
            s.value.push_back(to_double(path, in.get_file_line(), y, y_column.c_str()));
        }
    } catch (const io::error::base& e) {
        fail(path, e.what());
    }
    check_abscissa(path, s.t_star);
    return s;
}

PressureBand read_pressure_band(const std::string& path) {
    static constexpr const char* cols[4] = {"T_star", "P_star_p2_5", "P_star_median", "P_star_p97_5"};
    PressureBand b;
    try {
        TableReader<4> in(path);
        in.read_header(io::ignore_extra_column, cols[0], cols[1], cols[2], cols[3]);
        char* c[4] = {};
        while (in.read_row(c[0], c[1], c[2], c[3])) {
            const unsigned line = in.get_file_line();
            b.t_star.push_back(to_double(path, line, c[0], cols[0]));
            b.p2_5.push_back(to_double(path, line, c[1], cols[1]));
            b.median.push_back(to_double(path, line, c[2], cols[2]));
            b.p97_5.push_back(to_double(path, line, c[3], cols[3]));
            if (!(b.p2_5.back() <= b.median.back() && b.median.back() <= b.p97_5.back()))
                fail(path, "line " + std::to_string(line) + ": not p2.5 <= median <= p97.5");
        }
    } catch (const io::error::base& e) {
        fail(path, e.what());
    }
    check_abscissa(path, b.t_star);
    return b;
}

double interpolate_linear(const ReferenceSeries& series, double t_star) {
    const auto& t = series.t_star;
    if (t.empty() || t.size() != series.value.size())
        throw std::out_of_range("interpolate_linear: series '" + series.name + "' is empty or malformed");
    if (!(t_star >= t.front() && t_star <= t.back()))
        throw std::out_of_range("interpolate_linear: T* = " + std::to_string(t_star) +
                                " outside [" + std::to_string(t.front()) + ", " +
                                std::to_string(t.back()) + "] of '" + series.name + "'");
    const auto hi = std::lower_bound(t.begin(), t.end(), t_star);
    const std::size_t i = static_cast<std::size_t>(hi - t.begin());
    if (t[i] == t_star) return series.value[i];  // exact sample (covers front and back)
    const double w = (t_star - t[i - 1]) / (t[i] - t[i - 1]);
    return series.value[i - 1] + w * (series.value[i] - series.value[i - 1]);
}

}  // namespace wcbsmpm::tables
