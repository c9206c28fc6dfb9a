// The CSV writer: every row reaches the stream once, in order, across the writer's blocks, and
// every number reads back as exactly the double given (shortest round-trip formatting); a NaN is
// an empty field.
#include "flexarm/io/csv.hpp"
#include "flexarm/common/format.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace flexarm {
namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

TEST(Csv, EveryRowReachesTheStreamInOrderWithExactNumbers) {
  const std::vector<std::string> header = {"t", "a", "b", "c"};
  for (std::size_t rows : {0UL, 1UL, 255UL, 256UL, 257UL, 3001UL}) {
    std::vector<double> values;
    for (std::size_t k = 0; k < rows; ++k) {
      const double s = static_cast<double>(k);
      values.insert(values.end(), {1e-3 * s, std::sin(0.37 * s) / 3.0, -1.0 / (1.0 + s),
                                   std::exp(-1e-2 * s) * 1e-300});
    }
    std::ostringstream out;
    io::writeCsv(out, header, values.data(), rows);
    std::istringstream in(out.str());
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "t,a,b,c");
    std::size_t row = 0;
    while (std::getline(in, line)) {
      const std::vector<std::string> cells = fields(line);
      ASSERT_EQ(cells.size(), 4U) << line;
      for (std::size_t c = 0; c < 4; ++c) {
        double read = 0.0;
        const auto result =
            std::from_chars(cells[c].data(), cells[c].data() + cells[c].size(), read);
        ASSERT_EQ(result.ec, std::errc()) << cells[c];
        EXPECT_EQ(read, values[row * 4 + c]) << "row " << row << ", column " << c;
      }
      ++row;
    }
    EXPECT_EQ(row, rows);
  }
}

TEST(Csv, ANumberIsItsShortestRoundTripTextAndNanIsEmpty) {
  std::string text;
  appendShortest(text, 0.1);
  EXPECT_EQ(text, "0.1");
  text.clear();
  appendShortest(text, 1e-7);
  EXPECT_EQ(text, "1e-07");
  text.clear();
  appendShortest(text, -2.5);
  EXPECT_EQ(text, "-2.5");
  text.clear();
  appendShortest(text, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(text, "");
  const double values[] = {1.0, std::numeric_limits<double>::quiet_NaN(), 3.0};
  std::ostringstream out;
  io::writeCsv(out, {"x", "missing", "z"}, values, 1);
  EXPECT_EQ(out.str(), "x,missing,z\n1,,3\n");
}

}  // namespace
}  // namespace flexarm
