#include "cli.h"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <map>

namespace reliefseg::cli {

void setup_logging(const GlobalOptions& options) {
  auto logger = spdlog::stderr_logger_st("reliefseg");
  logger->set_pattern("reliefseg: %v");
  logger->set_level(options.quiet ? spdlog::level::warn : spdlog::level::info);
  spdlog::set_default_logger(logger);
}

void add_non_manifold_option(CLI::App& command, NonManifoldPolicy& policy) {
  const std::map<std::string, NonManifoldPolicy> names{{"split", NonManifoldPolicy::Split},
                                                       {"refuse", NonManifoldPolicy::Refuse}};
  command
      .add_option("--non-manifold", policy,
                  "non-manifold edges and vertices: split them apart (reported) or refuse the mesh")
      ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
      ->default_str("split");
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
  const int filled = kWidth * (done_ - 1) / std::max(stages_, 1);
  std::fprintf(stderr, "\r\033[K[%s%s] %d/%d %s", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, ' ').c_str(), done_, stages_, name_.c_str());
  std::fflush(stderr);
}

}  // namespace reliefseg::cli
