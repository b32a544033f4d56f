#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <type_traits>

#include "enum_names.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/io.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/relief/relief_classification.h"

namespace reliefseg::cli {

/// Exit codes every subcommand follows.
enum ExitCode : int {
  kSuccess = 0,
  kFailure = 1,   ///< an unexpected failure: a solver, an output that cannot be written
  kUsage = 2,     ///< bad command line
  kBadInput = 3,  ///< an unusable input file or user input
  kNoResult = 4,  ///< the method ran but its result failed its checks (the report says why)
};

/// Thrown by a subcommand whose method failed its checks after writing its report.
class NoResult : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Options shared by every subcommand.
struct GlobalOptions {
  bool quiet = false;
};

/// Sets up the stderr logger: progress and notes unless --quiet; errors always.
void setup_logging(const GlobalOptions& options);

/// A transform for an enum option: one of the names in the enum's table (enum_names.h), in any
/// case, becomes its value; anything else (the enum's numbers included) is refused with a
/// message listing the names, as is the option's help.
template <typename Enum>
CLI::Validator one_of() {
  const std::string list = "{" + names_joined<Enum>(",") + "}";
  return CLI::Validator(
      [list](std::string& input) -> std::string {
        const std::optional<Enum> value = from_name<Enum>(input);
        if (!value) return "'" + input + "' is not one of " + list;
        input = std::to_string(static_cast<std::underlying_type_t<Enum>>(*value));
        return {};
      },
      list);
}

/// A check for a number option: finite and positive (or, with `zero_allowed`, not negative).
/// CLI11's PositiveNumber lets NaN through and words its refusal as a range up to DBL_MAX.
inline CLI::Validator finite_number(bool zero_allowed) {
  const std::string kind = zero_allowed ? "non-negative" : "positive";
  return CLI::Validator(
      [zero_allowed, kind](std::string& input) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(input.c_str(), &end);
        const bool parsed = !input.empty() && end == input.c_str() + input.size();
        if (parsed && std::isfinite(x) && (x > 0 || (zero_allowed && x == 0))) return {};
        return "'" + input + "' is not a " + kind + " number";
      },
      zero_allowed ? "NONNEGATIVE" : "POSITIVE");
}

/// A library message with the parameters it names (the library's own words, such as "give the
/// relief height") followed by the option that sets them ("(--relief-height)").
std::string with_option_names(std::string message);

/// Adds `--non-manifold split|refuse` to a subcommand.
void add_non_manifold_option(CLI::App& command, NonManifoldPolicy& policy);

/// Adds `-r,--radius` and `--balls geodesic|euclidean` (the texture features' scale).
void add_texture_options(CLI::App& command, TextureFeatureOptions& options);

/// Adds the texture options and `--seed`, `--folds`, `--search-samples`.
void add_training_options(CLI::App& command, ClassificationOptions& options);

/// Adds `--select all|sffs|kappa`, `--regions marked|all`, `--region-gap`, `--svm-search` (the
/// grid search as `options.tuning`) and the training options: what `classify` and `extract`
/// share.
void add_classifier_options(CLI::App& command, ClassificationOptions& options);

/// Per-vertex values for the input file: those of its own vertices, the first
/// `input_vertices` of the mesh; the copies the reader appended when it split a non-manifold
/// vertex are left out (the original's value stands for them).
template <typename T>
std::span<const T> of_input_vertices(std::span<const T> values, const BuiltMesh& built) {
  return values.first(std::min(values.size(), built.report.input_vertices));
}

/// Checks, before any work, that the output folder `dir` can be written: it is a writable
/// folder, or the nearest of its ancestors that exists is one (the folder can be created).
/// Creates nothing. \throw IoError naming the folder and the reason.
void check_output_folder(const std::filesystem::path& dir);

/// The same for an output file: its folder can be written and the path is not a folder.
void check_output_file(const std::filesystem::path& file);

/// Creates `dir` (and its parents) if needed. \throw IoError if it cannot.
void create_output_folder(const std::filesystem::path& dir);

/// Prepares `dir` for a command's set of outputs: creates it and removes what an earlier run
/// of the command left there, its summary `last` first, then every file `ours` names and the
/// temporary files of writes a kill interrupted. The command writes `last` after every other
/// file, so a folder that holds `last` holds one whole set, of one run.
/// \throw IoError if the folder cannot be created or a file removed.
void start_output_set(const std::filesystem::path& dir, const std::string& last,
                      const std::function<bool(const std::string& name)>& ours);

/// Stage progress on stderr, drawn only when stderr is a terminal and not --quiet.
class ProgressBar {
 public:
  ProgressBar(const GlobalOptions& options, int stages);
  ~ProgressBar();
  void stage(const std::string& name);

 private:
  void draw() const;
  bool enabled_;
  int stages_;
  int done_ = 0;
  std::string name_;
};

void register_info(CLI::App& app, const GlobalOptions& global);
void register_convert(CLI::App& app, const GlobalOptions& global);
void register_synth(CLI::App& app, const GlobalOptions& global);
void register_score(CLI::App& app, const GlobalOptions& global);
void register_features(CLI::App& app, const GlobalOptions& global);
void register_score_parts(CLI::App& app, const GlobalOptions& global);
void register_classify(CLI::App& app, const GlobalOptions& global);
void register_kappa_table(CLI::App& app, const GlobalOptions& global);
void register_extract(CLI::App& app, const GlobalOptions& global);
void register_remesh(CLI::App& app, const GlobalOptions& global);
void register_partition(CLI::App& app, const GlobalOptions& global);
void register_relief_base(CLI::App& app, const GlobalOptions& global);
void register_transfer(CLI::App& app, const GlobalOptions& global);
void register_serve(CLI::App& app, const GlobalOptions& global);

}  // namespace reliefseg::cli
