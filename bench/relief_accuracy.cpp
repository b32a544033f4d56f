// The relief pipeline's accuracy over the random scene family, as a user runs it: for each seed
// and vertex count, `reliefseg synth random` draws the scene, `reliefseg extract` runs by each
// method on its spots and contours, and `reliefseg score` compares the result with the truth.
// Prints a table per method and size (median, 10th percentile and worst kappa, boundary distance
// both ways in mean edge lengths, the share of exit 4, confident wrong answers, seconds) and
// writes every run and the summary as JSON.
//   reliefseg_accuracy CLI [--seeds 10001-10040] [--vertices 14000,57000]
//                      [--methods classify,smooth,auto] [--json FILE] [--jobs N] [--work DIR]
//                      [--extract-args "--select all ..."]
// With --jobs above 1 scenes run side by side on one thread each: the kappas are the same, the
// seconds are not the single-run figures.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Settings {
  std::string cli, seeds = "10001-10040", json_path, work, extract_args;
  std::vector<std::size_t> vertices{14000, 57000};
  std::vector<std::string> methods{"classify", "smooth", "auto"};
  int jobs = 1;
};

/// Runs a shell command; its exit status and standard output.
std::pair<int, std::string> run(const std::string& command) {
  std::string output;
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return {-1, output};
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::string shell_quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

/// One scene by every method: a JSON record per method.
std::vector<json> run_scene(const Settings& s, std::uint64_t seed, std::size_t vertices) {
  const std::string cli =
      std::string(s.jobs > 1 ? "OMP_NUM_THREADS=1 " : "") + shell_quoted(s.cli) + " -q ";
  const fs::path dir = fs::path(s.work) / fmt::format("{}-{}", seed, vertices);
  const auto [synth_rc, synth_out] = run(fmt::format("{}synth random --seed {} --vertices {} -o {}",
                                                     cli, seed, vertices, shell_quoted(dir)));
  if (synth_rc != 0) return {{{"seed", seed}, {"vertices", vertices}, {"error", "synth failed"}}};
  json scene;
  std::ifstream(dir / "scene.json") >> scene;
  std::vector<json> records;
  for (const std::string& method : s.methods) {
    const fs::path out = dir / method;
    const auto start = std::chrono::steady_clock::now();
    const int rc = run(fmt::format("{}extract {} --spots {} --contour {} --method {} -o {} {}", cli,
                                   shell_quoted(dir / "mesh.ply"), shell_quoted(dir / "spots.json"),
                                   shell_quoted(dir / "contour.json"), method, shell_quoted(out),
                                   s.extract_args))
                       .first;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    json r = {{"seed", seed},
              {"vertices", vertices},
              {"method", method},
              {"exit", rc},
              {"seconds", seconds},
              {"texture", scene["texture"]},
              {"base", scene["base"]},
              {"top", scene["top"]},
              {"reliefs", scene["reliefs"]},
              {"step_to_texture", scene["step_to_texture"]},
              {"spot_radius_periods", scene["input"]["spot_radius_periods"]}};
    if (rc == 0) {
      const auto [score_rc, text] = run(fmt::format(
          "{}score --truth {} --labels {} --mesh {} --truth-boundary {} --boundary {} --json", cli,
          shell_quoted(dir / "gt_labels.txt"), shell_quoted(out / "labels.txt"),
          shell_quoted(dir / "mesh.ply"), shell_quoted(dir / "gt_boundary.json"),
          shell_quoted(out / "boundary.json")));
      if (score_rc == 0) {
        const json score = json::parse(text);
        r["kappa"] = score["kappa"];
        r["to_truth"] = score["boundary_distance"]["predicted_to_truth"];
        r["from_truth"] = score["boundary_distance"]["truth_to_predicted"];
      }
    }
    if (rc == 0 || rc == 4) {
      json report;
      std::ifstream(out / "report.json") >> report;
      r["problems"] = report["problems"];
      if (report.contains("fallback")) r["fallback"] = report["fallback_reason"];
      if (rc == 4) r["failure_reason"] = report["failure_reason"];
    }
    records.push_back(std::move(r));
  }
  return records;
}

double quantile(std::vector<double> x, double q) {
  if (x.empty()) return std::nan("");
  std::sort(x.begin(), x.end());
  return x[std::size_t(q * double(x.size() - 1) + 0.5)];
}

/// The distribution for one method and size.
json summarise(const std::vector<json>& runs) {
  std::vector<double> kappa, to_mean, to_p95, from_mean, from_p95, seconds;
  std::size_t exit4 = 0, errors = 0, wrong = 0, strong = 0, strong_ok = 0;
  json reasons = json::object();
  for (const json& r : runs) {
    seconds.push_back(r["seconds"]);
    const int rc = r["exit"];
    exit4 += rc == 4;
    if (rc == 4) {
      const std::string reason = r.value("failure_reason", "?");
      reasons[reason] = reasons.value(reason, 0) + 1;
    }
    errors += rc != 0 && rc != 4;
    const bool step_clear = r["step_to_texture"].get<double>() >= 1.5;
    strong += step_clear;
    if (rc != 0 || !r.contains("kappa")) continue;
    const double k = r["kappa"];
    kappa.push_back(k);
    wrong += k < 0.85;
    strong_ok += step_clear;
    to_mean.push_back(r["to_truth"]["mean"]), to_p95.push_back(r["to_truth"]["p95"]);
    from_mean.push_back(r["from_truth"]["mean"]), from_p95.push_back(r["from_truth"]["p95"]);
  }
  const double n = double(runs.size());
  return {{"runs", runs.size()},
          {"exit_4_share", double(exit4) / n},
          {"exit_4_reasons", reasons},
          {"other_failures", errors},
          {"kappa_median", quantile(kappa, 0.5)},
          {"kappa_p10", quantile(kappa, 0.1)},
          {"kappa_worst", quantile(kappa, 0)},
          {"confident_wrong", wrong},
          {"success_where_step_at_least_1.5_depth",
           strong ? double(strong_ok) / double(strong) : std::nan("")},
          {"result_to_truth_mean_median", quantile(to_mean, 0.5)},
          {"result_to_truth_p95_median", quantile(to_p95, 0.5)},
          {"truth_to_result_mean_median", quantile(from_mean, 0.5)},
          {"truth_to_result_p95_median", quantile(from_p95, 0.5)},
          {"seconds_median", quantile(seconds, 0.5)},
          {"seconds_max", quantile(seconds, 1)}};
}

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string item = text.substr(pos, comma - pos);
    const std::size_t dash = item.find('-');
    const std::uint64_t a = std::stoull(item.substr(0, dash));
    const std::uint64_t b = dash == std::string::npos ? a : std::stoull(item.substr(dash + 1));
    for (std::uint64_t s = a; s <= b; ++s) seeds.push_back(s);
    pos = comma + 1;
  }
  return seeds;
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  CLI::App app("reliefseg's relief accuracy over the random scene family");
  app.add_option("CLI", s.cli, "the reliefseg executable")->required()->check(CLI::ExistingFile);
  app.add_option("--seeds", s.seeds, "seeds: A-B or a comma list")->capture_default_str();
  app.add_option("--vertices", s.vertices, "vertex counts")->delimiter(',');
  app.add_option("--methods", s.methods, "extract methods")->delimiter(',');
  app.add_option("--json", s.json_path, "write every run and the summary here");
  app.add_option("--jobs", s.jobs, "scenes side by side, one thread each")
      ->check(CLI::Range(1, 64));
  app.add_option("--extract-args", s.extract_args, "more options for every extract run");
  app.add_option("--work", s.work, "folder for the scenes and results (default: a temporary one)");
  CLI11_PARSE(app, argc, argv);
  const bool temporary = s.work.empty();
  if (temporary)
    s.work = (fs::temp_directory_path() / fmt::format("reliefseg-accuracy-{}", getpid())).string();
  fs::create_directories(s.work);

  struct Task {
    std::uint64_t seed;
    std::size_t vertices;
  };
  std::vector<Task> tasks;
  for (std::size_t v : s.vertices) {
    for (std::uint64_t seed : parse_seeds(s.seeds)) tasks.push_back({seed, v});
  }
  std::vector<std::vector<json>> results(tasks.size());
  std::atomic<std::size_t> next = 0;
  std::mutex print;
  std::vector<std::thread> workers;
  for (int j = 0; j < s.jobs; ++j) {
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < tasks.size();) {
        results[i] = run_scene(s, tasks[i].seed, tasks[i].vertices);
        const std::lock_guard lock(print);
        for (const json& r : results[i]) {
          fmt::print(stderr, "seed {} {} {}: exit {} kappa {} {:.1f} s{}\n", tasks[i].seed,
                     tasks[i].vertices, r.value("method", "?"), r.value("exit", -1),
                     r.contains("kappa") ? fmt::format("{:.3f}", r["kappa"].get<double>()) : "-",
                     r.value("seconds", 0.0),
                     r.contains("failure_reason")
                         ? " (" + r["failure_reason"].get<std::string>() + ")"
                         : "");
        }
      }
    });
  }
  for (std::thread& t : workers) t.join();

  json all = json::array(), summary = json::object();
  for (const auto& scene : results) {
    for (const json& r : scene) all.push_back(r);
  }
  fmt::print(
      "| method | vertices | runs | exit 4 | kappa median | p10 | worst | kappa < 0.85 "
      "| result->truth mean / p95 | truth->result mean / p95 | s median | s max |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& method : s.methods) {
    for (std::size_t v : s.vertices) {
      std::vector<json> runs;
      for (const json& r : all) {
        if (r.value("method", "") == method && r["vertices"] == v) runs.push_back(r);
      }
      const json m = summarise(runs);
      summary[method][std::to_string(v)] = m;
      fmt::print(
          "| {} | {} | {} | {:.0f}% | {:.3f} | {:.3f} | {:.3f} | {} | {:.2f} / {:.2f} | "
          "{:.2f} / {:.2f} | {:.1f} | {:.1f} |\n",
          method, v, runs.size(), 100 * m["exit_4_share"].get<double>(),
          m["kappa_median"].get<double>(), m["kappa_p10"].get<double>(),
          m["kappa_worst"].get<double>(), m["confident_wrong"].get<std::size_t>(),
          m["result_to_truth_mean_median"].get<double>(),
          m["result_to_truth_p95_median"].get<double>(),
          m["truth_to_result_mean_median"].get<double>(),
          m["truth_to_result_p95_median"].get<double>(), m["seconds_median"].get<double>(),
          m["seconds_max"].get<double>());
    }
  }
  fmt::print("\nexit 4 by failure_reason:\n");
  for (const std::string& method : s.methods) {
    for (std::size_t v : s.vertices) {
      std::string line;
      for (const auto& [reason, count] :
           summary[method][std::to_string(v)]["exit_4_reasons"].items())
        line += fmt::format(" {} {},", reason, count.get<int>());
      if (!line.empty()) line.pop_back();
      fmt::print("- {} {}:{}\n", method, v, line.empty() ? " none" : line);
    }
  }
  if (!s.json_path.empty()) {
    std::ofstream(s.json_path)
        << json{{"seeds", s.seeds}, {"summary", summary}, {"runs", all}}.dump(1) << "\n";
  }
  if (temporary) fs::remove_all(s.work);
  return 0;
}
