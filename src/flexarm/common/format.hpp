#pragma once
// How numbers become text, in one place: the shortest digits that read back exactly (CSV cells,
// sweep values, JSON-like lists), and a fixed number of significant digits (messages, tables);
// and back: the number a cell or an option's text spells.

#include <optional>
#include <string>

namespace flexarm {

/// Appends the shortest decimal text that reads back as exactly `value` (std::to_chars: fixed or
/// scientific, whichever is shorter). NaN appends nothing: an empty field stands for a value that
/// was not measured.
void appendShortest(std::string& text, double value);

/// The shortest decimal text that reads back as exactly `value`; "nan" for a NaN.
[[nodiscard]] std::string formatShortest(double value);

/// `value` with at most `digits` significant digits and no trailing zeros (printf's %g: fixed or
/// scientific as the exponent asks), as messages and tables show numbers.
[[nodiscard]] std::string formatSignificant(double value, int digits = 6);

/// The number the whole of `text` spells (strtod's forms: decimal, scientific, "nan", "inf"), or
/// none for empty text or text with anything else in it. The caller decides whether a non-finite
/// value is acceptable.
[[nodiscard]] std::optional<double> parseNumber(const std::string& text);

}  // namespace flexarm
