#pragma once
// CSV tables of numbers, written as they are given: the writer knows column names and doubles,
// nothing of what they mean.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace flexarm::io {

/// Appends the shortest decimal text that reads back as exactly `value` (std::to_chars: fixed or
/// scientific, whichever is shorter); an empty field for a NaN, which stands for a value that
/// was not measured.
void appendNumber(std::string& text, double value);

/// Writes the header line (names joined by commas), then `rows` lines of header.size() numbers
/// each, taken row by row from `values` (row-major). Throws nothing itself; the caller checks the
/// stream.
void writeCsv(std::ostream& out, const std::vector<std::string>& header, const double* values,
              std::size_t rows);

}  // namespace flexarm::io
