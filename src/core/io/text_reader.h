#pragma once

#include <fmt/format.h>
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

#include "reliefseg/core/errors.h"

namespace reliefseg::io_detail {

/// Line-by-line reading of a text file in memory, with the line number for messages.
class TextReader {
 public:
  TextReader(std::string_view data, std::string_view name) : data_(data), name_(name) {}

  /// The next line without its line ending; false at the end of the data.
  bool next_line(std::string_view& line) {
    if (pos_ >= data_.size()) return false;
    const std::size_t end = data_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? data_.size() : end;
    line = data_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = stop + 1;
    ++line_;
    return true;
  }
  std::size_t remaining_bytes() const { return pos_ >= data_.size() ? 0 : data_.size() - pos_; }
  std::size_t line_number() const { return line_; }
  std::size_t position() const { return pos_ > data_.size() ? data_.size() : pos_; }

  [[noreturn]] void fail(std::string_view message) const {
    if (line_ == 0) throw InvalidInput(fmt::format("{}: {}", name_, message));
    throw InvalidInput(fmt::format("{}:{}: {}", name_, line_, message));
  }

 private:
  std::string_view data_;
  std::string name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/// Whitespace-separated tokens of one line.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : line_(line) {}
  bool next(std::string_view& token) {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    if (pos_ >= line_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < line_.size() && !is_space(line_[pos_])) ++pos_;
    token = line_.substr(start, pos_ - start);
    return true;
  }

 private:
  std::string_view line_;
  std::size_t pos_ = 0;
};

inline bool parse_number(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

inline bool parse_number(std::string_view token, std::int64_t& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

/// The first line that is neither empty nor a '#' comment; false at the end.
inline bool next_content_line(TextReader& reader, std::string_view& line) {
  while (reader.next_line(line)) {
    std::string_view token;
    Tokens tokens(line);
    if (tokens.next(token) && token.front() != '#') return true;
  }
  return false;
}

}  // namespace reliefseg::io_detail
