#include "reliefseg/core/label_io.h"

#include <fmt/format.h>

#include "io/text_reader.h"
#include "reliefseg/core/io.h"

namespace reliefseg {

std::vector<int> read_labels(const std::filesystem::path& path) {
  return parse_labels(read_file(path), path.string());
}

std::vector<int> parse_labels(std::string_view text, std::string_view name) {
  io_detail::TextReader reader(text, name);
  std::vector<int> labels;
  std::string_view line;
  while (reader.next_line(line)) {
    io_detail::Tokens tokens(line);
    std::string_view token, extra;
    if (!tokens.next(token)) continue;
    std::int64_t value = 0;
    if (!io_detail::parse_number(token, value) || value < INT32_MIN || value > INT32_MAX ||
        tokens.next(extra)) {
      reader.fail(fmt::format("expected one integer label, found '{}'", line));
    }
    labels.push_back(int(value));
  }
  return labels;
}

void write_labels(const std::filesystem::path& path, std::span<const int> labels) {
  fmt::memory_buffer out;
  for (int label : labels) fmt::format_to(std::back_inserter(out), "{}\n", label);
  write_file_atomically(path, std::string_view(out.data(), out.size()));
}

}  // namespace reliefseg
