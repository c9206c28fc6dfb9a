#pragma once
// CSV tables of numbers, written as they are given: the writer knows column names and doubles,
// nothing of what they mean.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace flexarm::io {

/// Appends a text cell: nothing for empty text, else the text in double quotes with quotes doubled
/// and line breaks as spaces (a message, the swept words, warnings).
void appendCsvText(std::string& line, const std::string& text);

/// Writes the header line (names joined by commas), then `rows` lines of header.size() numbers
/// each (common/format.hpp's shortest digits; an empty field for a NaN, a value not measured),
/// taken row by row from `values` (row-major). Throws nothing itself; the caller checks the stream.
void writeCsv(std::ostream& out, const std::vector<std::string>& header, const double* values,
              std::size_t rows);

}  // namespace flexarm::io
