#include "cli.h"

#include <fmt/format.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <string_view>
#include <utility>

namespace reliefseg::cli {

void setup_logging(const GlobalOptions& options) {
  auto logger = spdlog::stderr_logger_st("reliefseg");
  logger->set_pattern("reliefseg: %v");
  logger->set_level(options.quiet ? spdlog::level::warn : spdlog::level::info);
  spdlog::set_default_logger(logger);
}

void add_non_manifold_option(CLI::App& command, NonManifoldPolicy& policy) {
  command
      .add_option("--non-manifold", policy,
                  "non-manifold edges and vertices: split them apart (reported) or refuse the mesh")
      ->transform(one_of<NonManifoldPolicy>())
      ->default_str("split");
}

void add_texture_options(CLI::App& command, TextureFeatureOptions& options) {
  command
      .add_option(
          "-r,--radius", options.radius,
          "largest ball radius r (default 8 x the mean edge length of the parts of the mesh "
          "the vertices, spots or contours lie on)")
      ->check(finite_number(false));
  command.add_option("--balls", options.neighbourhood, "geodesic or euclidean balls")
      ->transform(one_of<Neighbourhood>())
      ->default_str("geodesic");
}

void add_training_options(CLI::App& command, ClassificationOptions& options) {
  add_texture_options(command, options.texture);
  command.add_option("--seed", options.seed, "seed of the training sample and the folds")
      ->check(finite_number(true))
      ->capture_default_str();
  command.add_option("--folds", options.folds, "k of the k-fold cross-validations")
      ->check(CLI::Range(2, 20))
      ->capture_default_str();
  command
      .add_option("--search-samples", options.search_samples,
                  "training vertices (a stratified sample) on which features are assessed")
      ->check(CLI::Range(std::size_t(20), std::size_t(1) << 30))
      ->capture_default_str();
  command
      .add_option("--training-samples", options.max_training_samples,
                  "spot vertices (a stratified sample) the final SVM is trained on")
      ->check(CLI::Range(std::size_t(20), std::size_t(1) << 30))
      ->capture_default_str();
}

void add_classifier_options(CLI::App& command, ClassificationOptions& options) {
  command
      .add_option("--select", options.strategy,
                  "features: all 81, chosen by SFFS, or those with single-feature kappa > 0.75")
      ->transform(one_of<FeatureStrategy>())
      ->default_str("sffs");
  command
      .add_option("--regions", options.regions,
                  "only relief regions holding a relief spot, or every region the SVM finds")
      ->transform(one_of<RegionFilter>())
      ->default_str("marked");
  command
      .add_option("--region-gap", options.region_gap,
                  "with --regions marked, also keep relief regions within this many r of a "
                  "kept one")
      ->check(finite_number(true))
      ->capture_default_str();
  command.add_flag_callback(
      "--svm-search", [&options] { options.tuning = SvmTuning::GridSearch; },
      "choose (C, gamma) by cross-validated grid search (default C = 1, "
      "gamma = 1/#features)");
  add_training_options(command, options);
}

std::string with_option_names(std::string message) {
  static const std::pair<std::string_view, std::string_view> kOptions[] = {
      {"give the relief height h", "--relief-height"},
      {"the split policy for non-manifold input", "--non-manifold split"},
      {"at least 1000 vertices", "--vertices"},
      {"weld its coincident vertices", "reliefseg convert --weld"},
  };
  for (const auto& [words, option] : kOptions) {
    const std::size_t at = message.find(words);
    if (at != std::string::npos) message.insert(at + words.size(), fmt::format(" ({})", option));
  }
  return message;
}

void check_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::path existing = dir.empty() ? "." : dir;
  while (!std::filesystem::exists(existing, ec) && existing.has_parent_path() &&
         existing.parent_path() != existing) {
    existing = existing.parent_path();
  }
  if (!std::filesystem::exists(existing, ec)) existing = ".";
  if (!std::filesystem::is_directory(existing, ec)) {
    throw IoError(fmt::format("{}: cannot write the output there ({} is not a folder)",
                              dir.string(), existing.string()));
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw IoError(fmt::format("{}: cannot write the output there ({}: {})", dir.string(),
                              existing.string(), std::strerror(errno)));
  }
}

void check_output_file(const std::filesystem::path& file) {
  check_output_folder(file.has_parent_path() ? file.parent_path() : ".");
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw IoError(fmt::format("{}: cannot write the output there (it is a folder)", file.string()));
  }
}

void create_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) {
    throw IoError(
        fmt::format("{}: cannot create the output folder ({})", dir.string(), ec.message()));
  }
}

void start_output_set(const std::filesystem::path& dir, const std::string& last,
                      const std::function<bool(const std::string& name)>& ours) {
  create_output_folder(dir);
  const auto remove = [&](const std::filesystem::path& file) {
    std::error_code ec;
    std::filesystem::remove(file, ec);
    if (ec) {
      throw IoError(fmt::format("{}: cannot remove an earlier run's output ({})", file.string(),
                                ec.message()));
    }
  };
  remove(dir / last);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const bool interrupted = name.starts_with(".") && name.find(".tmp-") != std::string::npos;
    if (entry.is_regular_file() && (ours(name) || interrupted)) remove(entry.path());
  }
}

ProgressBar::ProgressBar(const GlobalOptions& options, int stages)
    : enabled_(!options.quiet && ::isatty(STDERR_FILENO)), stages_(stages) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && done_ > 0) std::fputs("\r\033[K", stderr);
}

void ProgressBar::stage(const std::string& name) {
  name_ = name;
  ++done_;
  draw();
}

void ProgressBar::draw() const {
  if (!enabled_) return;
  constexpr int kWidth = 24;
  const int filled = std::clamp(kWidth * (done_ - 1) / std::max(stages_, 1), 0, kWidth);
  std::fprintf(stderr, "\r\033[K[%s%s] %d/%d %s", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, ' ').c_str(), done_, stages_, name_.c_str());
  std::fflush(stderr);
}

}  // namespace reliefseg::cli
