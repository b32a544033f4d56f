#pragma once

#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace reliefseg {

/// Reads one integer label per line (per vertex for relief labels, per face for the
/// Princeton benchmark's .seg files); blank lines are skipped.
/// \throw InvalidInput naming the file and line of a value that is not an integer.
std::vector<int> read_labels(const std::filesystem::path& path);
/// The same from a file's text, `name` standing for the file in messages.
std::vector<int> parse_labels(std::string_view text, std::string_view name);

/// Writes one label per line, atomically. \throw IoError.
void write_labels(const std::filesystem::path& path, std::span<const int> labels);

}  // namespace reliefseg
