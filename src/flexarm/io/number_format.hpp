#pragma once
// Doubles as the shortest decimal text that reads back to the same double.

namespace flexarm::io {

/// The longest text formatShortest() writes ("-2.2250738585072014e-308").
constexpr int kShortestDoubleChars = 24;

/// Writes `value` at `out` (room for kShortestDoubleChars) and returns the end: the same
/// characters as std::to_chars(out, end, value), the shortest round-trip form in fixed or
/// scientific notation, whichever is shorter (fixed on a tie). The shortest digits come from
/// Dragonbox (Jeon, 2020; Debian's libdragonbox-dev), about four times faster than libstdc++'s
/// Ryu here; the notation is laid out here. Values std::to_chars prints through a different path
/// (zero, infinities, NaN, and integers of more than 17 digits, which it writes exactly) are left
/// to it. tests/io/number_format_test.cpp compares the two on millions of values.
char* formatShortest(double value, char* out);

}  // namespace flexarm::io
