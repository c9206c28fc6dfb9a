#include "flexarm/io/csv.hpp"

#include "flexarm/common/format.hpp"

namespace flexarm::io {
namespace {
// Lines formatted before the text goes to the stream (keeps the buffer small and the writes few).
constexpr std::size_t kRowsPerWrite = 256;
}  // namespace

void appendCsvText(std::string& line, const std::string& text) {
  if (text.empty()) {
    return;
  }
  line += '"';
  for (const char c : text) {
    if (c == '"') {
      line += "\"\"";
    } else {
      line += (c == '\n' || c == '\r') ? ' ' : c;
    }
  }
  line += '"';
}

void writeCsv(std::ostream& out, const std::vector<std::string>& header, const double* values,
              std::size_t rows) {
  std::string text;
  for (std::size_t k = 0; k < header.size(); ++k) {
    text += (k == 0 ? "" : ",") + header[k];
  }
  text += '\n';
  const std::size_t columns = header.size();
  for (std::size_t row = 0; row < rows; ++row) {
    const double* line = values + row * columns;
    for (std::size_t k = 0; k < columns; ++k) {
      if (k > 0) {
        text += ',';
      }
      appendShortest(text, line[k]);
    }
    text += '\n';
    if ((row + 1) % kRowsPerWrite == 0) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    }
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace flexarm::io
