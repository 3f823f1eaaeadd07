/// \file reference_table.hpp
/// Reader for the project's experimental reference tables (reference_data/):
/// comma-separated, '#' comment lines first, then one header row of column
/// names, then rows of numbers.
#pragma once

#include <string>
#include <vector>

namespace wcbsmpm::tables {

/// One experimental curve value(T*), sampled at strictly increasing T*.
struct ReferenceSeries {
    std::string name;            ///< "<file stem>:<value column>", e.g. "surge_front:L_star"
    std::vector<double> t_star;  ///< abscissa (dimensionless time T*), strictly increasing
    std::vector<double> value;   ///< ordinate, same length as t_star
};

/// Reads the columns named x_column (abscissa) and y_column (ordinate) of a
/// reference table; other columns are ignored.
/// \throws std::runtime_error naming the file if it cannot be opened, a column
///         is missing, a cell is empty or not a finite number, there are no
///         data rows, or the abscissa is not strictly increasing.
ReferenceSeries read_two_column_table(const std::string& path, const std::string& x_column,
                                      const std::string& y_column);

/// Reads one named numeric column of any table in this dialect (also the
/// solver's probes.csv). \throws std::runtime_error naming the file.
std::vector<double> read_column(const std::string& path, const std::string& column);

/// read_column, but an empty cell or "nan" reads as NaN (columns that may hold no value, e.g.
/// bench.csv's timings of a run that failed before it was timed). \throws as read_column.
std::vector<double> read_column_or_nan(const std::string& path, const std::string& column);

/// The header row's column names, in file order (the first line that is not a '#' comment, split at ',',
/// blanks trimmed). \throws std::runtime_error naming the file if it cannot be opened or has no header.
std::vector<std::string> read_header(const std::string& path);

/// Whether the table's header names the column. \throws std::runtime_error naming the file if it
/// cannot be opened or has no header.
bool has_column(const std::string& path, const std::string& column);

/// Reads one named column as text, one string per data row, cells as written (empty cells kept).
/// \throws std::runtime_error naming the file if it cannot be opened or the column is missing.
std::vector<std::string> read_text_column(const std::string& path, const std::string& column);

/// Pressure percentile band over repeated experiments (P* = p/(rho g H)).
struct PressureBand {
    std::vector<double> t_star;  ///< strictly increasing
    std::vector<double> p2_5;    ///< 2.5 % percentile
    std::vector<double> median;  ///< median
    std::vector<double> p97_5;   ///< 97.5 % percentile
};

/// Reads columns T_star, P_star_p2_5, P_star_median, P_star_p97_5.
/// \throws std::runtime_error naming the file on the errors listed for
///         read_two_column_table, and if p2_5 <= median <= p97_5 fails in a row.
PressureBand read_pressure_band(const std::string& path);

/// Piecewise-linear interpolation of series at t_star. No clamping and no
/// extrapolation: the series' own points are the only data.
/// \throws std::out_of_range if t_star is NaN or outside
///         [series.t_star.front(), series.t_star.back()], or the series is empty
///         (or its t_star and value sizes differ).
double interpolate_linear(const ReferenceSeries& series, double t_star);

}  // namespace wcbsmpm::tables
