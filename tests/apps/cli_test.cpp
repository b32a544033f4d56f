// The CLI's conventions: exit codes, one error line, --json, atomic outputs.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "reliefseg/core/io.h"
#include "reliefseg/synth/primitives.h"
#include "test_support.h"

namespace reliefseg {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("reliefseg-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun run(const std::string& args) const { return run_limited(0, args); }
  /// Runs the CLI with its address space limited to `mb` megabytes (0: no limit). A run that
  /// hangs ends after 300 s with timeout's exit code 124 (every run here takes seconds, the
  /// sanitizer build's longest under a minute), so that the test fails then instead of holding
  /// CI to ctest's limit: a run out of memory once hung at exit in a thread pool.
  CliRun run_limited(int mb, const std::string& args) const {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string limit = mb > 0 ? fmt::format("ulimit -v {}; ", mb * 1000) : "";
    const std::string command = limit + "timeout -k 10 300 '" + RELIEFSEG_CLI + "' " + args + " >" +
                                quoted(out) + " 2>" + quoted(err) + " </dev/null";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }
  static std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }
  static std::size_t errors(const std::string& s) {
    std::size_t n = 0;
    for (std::size_t at = s.find("reliefseg: error: "); at != std::string::npos;
         at = s.find("reliefseg: error: ", at + 1)) {
      ++n;
    }
    return n;
  }
  static std::size_t lines(const std::string& s) {
    return std::size_t(std::count(s.begin(), s.end(), '\n'));
  }

  fs::path dir_;
};

TEST_F(Cli, HelpForEverySubcommand) {
  EXPECT_EQ(run("--help").code, 0);
  for (const char* sub : {"info", "convert"}) {
    const CliRun r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("--non-manifold"), std::string::npos) << r.out;
  }
  for (const char* sub : {"synth", "score", "score-parts", "features", "classify", "kappa-table",
                          "extract", "remesh", "partition"})
    EXPECT_EQ(run(std::string(sub) + " --help").code, 0);
}

TEST_F(Cli, UsageErrorsExitTwoWithOneLine) {
  // A negative seed wrapped round to 2^64 - 1; an unknown feature was bad input (exit 3).
  for (const char* args :
       {"", "info", "frobnicate", "info --bogus x.off", "convert a.off",
        "synth random --seed -1 -o s", "classify m.ply --spots s.json --seed -1 -o o",
        "partition m.off -k 2 --seed -1 -o o", "features m.ply --features F_10 -o f.npy"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("reliefseg: error: ", 0), 0u) << r.err;
  }
}

TEST_F(Cli, NumberOptionsRefuseNonFiniteValues) {
  // Checked before any file is read: NaN, infinities, zero where it must be positive, junk.
  for (const auto& [args, message] :
       {std::pair{"extract m.ply --contour c.json --relief-height nan -o o",
                  "--relief-height: 'nan' is not a positive number"},
        std::pair{"extract m.ply --contour c.json --relief-height 0 -o o",
                  "--relief-height: '0' is not a positive number"},
        std::pair{"classify m.ply --spots s.json -r inf -o o",
                  "--radius: 'inf' is not a positive number"},
        std::pair{"classify m.ply --spots s.json --region-gap -1 -o o",
                  "--region-gap: '-1' is not a non-negative number"},
        std::pair{"partition m.ply --texture-floor 2x -o o",
                  "--texture-floor: '2x' is not a non-negative number"},
        std::pair{"synth random --seed -1 -o s", "--seed: '-1' is not a non-negative number"}}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  EXPECT_EQ(run("-q classify --help").out.find("1797693"), std::string::npos);
}

TEST_F(Cli, BadInputExitsThreeWithOneLineNamingTheFile) {
  for (const auto& entry : fs::directory_iterator(test::test_data_dir() / "malformed")) {
    const CliRun r = run("info " + quoted(entry.path()));
    EXPECT_EQ(r.code, 3) << entry.path();
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(entry.path().string()), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  EXPECT_EQ(run("info /nonexistent.off").code, 3);
}

TEST_F(Cli, AnUnwritableOutputIsRefusedBeforeAnyWork) {
  // The output under a regular file: refused before the mesh (which does not exist) is read,
  // not after the whole computation.
  const fs::path file = dir_ / "a-file";
  std::ofstream(file) << "x";
  const std::string out = quoted(file / "out");
  for (const std::string& args :
       {"extract missing.ply --contour c.json -o " + out,
        "classify missing.ply --spots s.json -o " + out, "features missing.ply -o " + out + ".npy",
        "convert missing.ply " + out + ".off", "partition missing.ply -k 2 -o " + out,
        "remesh missing.ply --faces 100 -o " + out, "synth bird-dimples -o " + out,
        "relief-base missing.ply --labels l.txt -o " + out,
        "transfer missing --onto missing.ply --at 0,0,0 -o " + out}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 1) << args;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("cannot write the output there (" + file.string() + " is not a folder)"),
              std::string::npos)
        << r.err;
  }
  fs::create_directories(dir_ / "f.npy");
  const CliRun folder = run("features missing.ply -o " + quoted(dir_ / "f.npy"));
  EXPECT_EQ(folder.code, 1);
  EXPECT_NE(folder.err.find("(it is a folder)"), std::string::npos) << folder.err;
}

TEST_F(Cli, InfoJsonDescribesTheSharedMeshes) {
  // psb-train's 129 benchmark models are the library's to load (SharedData): through the CLI
  // they would take no other path than psb-dev's.
  std::size_t meshes = 0, expected = 0;
  for (const auto& [folder, count] : test::shared_mesh_folders()) {
    if (folder == "psb-train") continue;
    expected += count;
    for (const auto& entry : fs::recursive_directory_iterator(test::data_dir() / folder)) {
      if (entry.path().extension() != ".off") continue;
      const CliRun r = run("info --json " + quoted(entry.path()));
      ASSERT_EQ(r.code, 0) << entry.path() << r.err;
      const auto j = nlohmann::json::parse(r.out);
      EXPECT_GT(j["vertices"].get<int>(), 0);
      const int chi = j["vertices"].get<int>() - j["edges"].get<int>() + j["faces"].get<int>();
      EXPECT_EQ(j["euler_characteristic"].get<int>(), chi);
      // chi = 2C - B - 2g for orientable surfaces: the genus is a whole non-negative number.
      const int twice_genus = 2 * j["components"].get<int>() - j["boundary_loops"].get<int>() - chi;
      EXPECT_EQ(twice_genus, 2 * j["genus"].get<int>());
      EXPECT_GE(twice_genus, 0);
      EXPECT_GT(j["mean_edge_length"].get<double>(), 0);
      EXPECT_TRUE(j["manifold"].get<bool>());
      ++meshes;
    }
  }
  EXPECT_EQ(meshes, expected);
}

TEST_F(Cli, InfoReportsRepairs) {
  const fs::path book = dir_ / "book.obj";
  std::ofstream(book)
      << "v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n";
  const CliRun r = run("info --json " + quoted(book));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["manifold"].get<bool>());
  EXPECT_EQ(j["non_manifold_edges"].get<int>(), 1);
  EXPECT_EQ(j["added_vertices"].get<int>(), 2);
  const CliRun refused = run("info --non-manifold refuse " + quoted(book));
  EXPECT_EQ(refused.code, 3);
  EXPECT_NE(refused.err.find("non-manifold edge between vertices 0 and 1"), std::string::npos);
  // The library names its policy; the CLI adds the option that sets it.
  EXPECT_NE(refused.err.find("the split policy for non-manifold input (--non-manifold split)"),
            std::string::npos)
      << refused.err;
}

TEST_F(Cli, ConvertWritesAtomicallyOrNothing) {
  const fs::path cube = test::test_data_dir() / "valid" / "cube.obj";
  const CliRun ok = run("convert " + quoted(cube) + " " + quoted(dir_ / "cube.ply"));
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(run("info " + quoted(dir_ / "cube.ply")).code, 0);
  EXPECT_EQ(run("-q convert " + quoted(cube) + " " + quoted(dir_ / "quiet.off")).err, "");

  const CliRun missing_dir =
      run("convert " + quoted(cube) + " " + quoted(dir_ / "no" / "cube.ply"));
  EXPECT_EQ(missing_dir.code, 1);
  EXPECT_EQ(errors(missing_dir.err), 1u) << missing_dir.err;
  const CliRun stl = run("convert " + quoted(cube) + " " + quoted(dir_ / "cube.stl"));
  EXPECT_EQ(stl.code, 3);
  EXPECT_FALSE(fs::exists(dir_ / "cube.stl"));
  const CliRun bad = run("convert " + quoted(test::test_data_dir() / "malformed" / "nan.off") +
                         " " + quoted(dir_ / "nan.ply"));
  EXPECT_EQ(bad.code, 3);
  EXPECT_FALSE(fs::exists(dir_ / "nan.ply"));
}

TEST_F(Cli, SynthWritesASceneThatScoresPerfectlyAgainstItself) {
  const CliRun list = run("synth --list");
  EXPECT_EQ(list.code, 0);
  EXPECT_EQ(lines(list.out), 10u);  // the seven relief scenes, random, two part scenes
  const fs::path scene = dir_ / "bird";
  const CliRun made = run("synth bird-dimples --vertices 5000 --seed 2 -o " + quoted(scene));
  ASSERT_EQ(made.code, 0) << made.err;
  for (const char* file : {"mesh.ply", "gt_labels.txt", "gt_boundary.json", "spots.json",
                           "contour.json", "scene.json"}) {
    EXPECT_TRUE(fs::exists(scene / file)) << file;
  }
  const auto info = nlohmann::json::parse(slurp(scene / "scene.json"));
  EXPECT_EQ(info["relief_height"].get<double>(), 2.4);
  const std::string gt = quoted(scene / "gt_labels.txt"),
                    boundary = quoted(scene / "gt_boundary.json");
  const CliRun score =
      run("score --json --truth " + gt + " --labels " + gt + " --mesh " +
          quoted(scene / "mesh.ply") + " --truth-boundary " + boundary + " --boundary " + boundary);
  ASSERT_EQ(score.code, 0) << score.err;
  const auto j = nlohmann::json::parse(score.out);
  EXPECT_EQ(j["kappa"].get<double>(), 1.0);
  EXPECT_EQ(j["boundary_distance"]["predicted_to_truth"]["p95"].get<double>(), 0.0);
  // A boundary point off the mesh (at 1e6 the sampling never ended, at 1e8 it overflowed) is
  // refused, naming the file and the point.
  auto far = nlohmann::json::parse(slurp(scene / "gt_boundary.json"));
  far["contours"][0]["points"][0] = {1e6, 0, 0};
  std::ofstream(dir_ / "far.json") << far.dump();
  const CliRun off =
      run("score --truth " + gt + " --labels " + gt + " --mesh " + quoted(scene / "mesh.ply") +
          " --truth-boundary " + boundary + " --boundary " + quoted(dir_ / "far.json"));
  EXPECT_EQ(off.code, 3) << off.err;
  EXPECT_NE(off.err.find("far.json: point 0 of curve 0 lies"), std::string::npos) << off.err;
  EXPECT_EQ(run("synth nothing -o " + quoted(dir_ / "x")).code, 3);
  EXPECT_EQ(run("synth bird-dimples").code, 2);
}

TEST_F(Cli, ScoreRefusesContradictoryOrMismatchedInput) {
  const fs::path a = dir_ / "a.txt", b = dir_ / "b.txt";
  std::ofstream(a) << "0\n1\n1\n";
  std::ofstream(b) << "0\n1\n";
  EXPECT_EQ(run("score --truth " + quoted(a) + " --labels " + quoted(b)).code, 3);
  EXPECT_EQ(
      run("score --truth " + quoted(a) + " --labels " + quoted(a) + " --boundary x.json").code, 2);
  const CliRun ok = run("score --truth " + quoted(a) + " --labels " + quoted(a));
  EXPECT_EQ(ok.code, 0);
  EXPECT_NE(ok.out.find("kappa     1.0000"), std::string::npos) << ok.out;
}

TEST_F(Cli, FeaturesOfAMeshWithoutExtentSayWhy) {
  // Every vertex of a grid in one place: the default radius is 0 (the program aborted).
  const fs::path point = dir_ / "point.off";
  {
    std::ofstream off(point);
    off << "OFF\n9 8 0\n";
    for (int v = 0; v < 9; ++v) off << "0 0 0\n";
    for (int y = 0; y < 2; ++y) {
      for (int x = 0; x < 2; ++x) {
        const int v = 3 * y + x;
        off << "3 " << v << " " << v + 1 << " " << v + 4 << "\n3 " << v << " " << v + 4 << " "
            << v + 3 << "\n";
      }
    }
  }
  const CliRun r = run("features " + quoted(point) + " -o " + quoted(dir_ / "f.npy"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("no measurable length"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "f.npy"));
}

TEST_F(Cli, FeaturesRunOutOfMemoryWithOneErrorLine) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limits below";
#else
  // Under address-space limits from 60 to 85 MB the 60k-vertex bird runs out of memory at
  // different points, several of them inside the features' parallel loops, from which a
  // std::bad_alloc ended the program in std::terminate (exit 134).
  const fs::path scene = dir_ / "bird";
  ASSERT_EQ(run("synth bird-dimples -o " + quoted(scene)).code, 0);
  int out_of_memory = 0;
  for (int mb = 60; mb <= 85; mb += 5) {
    const CliRun r =
        run_limited(mb, "features " + quoted(scene / "mesh.ply") + " -o " + quoted(dir_ / "f.npy"));
    if (r.code == 0) continue;
    EXPECT_EQ(r.code, 1) << mb << " MB: " << r.err;
    EXPECT_EQ(errors(r.err), 1u) << mb << " MB: " << r.err;
    EXPECT_NE(r.err.find("reliefseg: error: out of memory"), std::string::npos) << r.err;
    ++out_of_memory;
  }
  EXPECT_GT(out_of_memory, 0);
#endif
}

TEST_F(Cli, FeaturesWriteANumpyMatrixAndItsColumns) {
  const fs::path scene = dir_ / "pits";
  ASSERT_EQ(run("-q synth figure-pits --vertices 3000 -o " + quoted(scene)).code, 0);
  const fs::path npy = dir_ / "f.npy";
  const CliRun r =
      run("features " + quoted(scene / "mesh.ply") + " --features F_69,F_11,80 --vertices " +
          quoted(scene / "spots.json") + " -o " + quoted(npy));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string bytes = slurp(npy);
  ASSERT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t header =
      std::size_t(std::uint8_t(bytes[8])) | std::size_t(std::uint8_t(bytes[9])) << 8;
  EXPECT_EQ((10 + header) % 64, 0u);
  const auto sidecar = nlohmann::json::parse(slurp(dir_ / "f.json"));
  const std::size_t rows = sidecar["vertices"].size();
  EXPECT_GT(rows, 10u);
  EXPECT_NE(bytes.find("'shape': (" + std::to_string(rows) + ", 3)"), std::string::npos);
  EXPECT_EQ(bytes.size(), 10 + header + 4 * rows * 3);
  EXPECT_EQ(sidecar["columns"][0]["name"], "F_69");
  EXPECT_EQ(sidecar["columns"][2]["name"], "F_99");
  EXPECT_EQ(  // an unknown feature is a usage error
      run("features " + quoted(scene / "mesh.ply") + " --features F_00 -o " + quoted(npy)).code, 2);
  EXPECT_EQ(run("features " + quoted(scene / "mesh.ply") + " -o " + quoted(dir_ / "f.csv")).code,
            3);
}

TEST_F(Cli, ClassifyWritesLabelsColoursAndAReport) {
  const fs::path scene = dir_ / "bird";
  ASSERT_EQ(run("-q synth bird-dimples --vertices 6000 -o " + quoted(scene)).code, 0);
  const fs::path out = dir_ / "out";
  const CliRun r = run("classify " + quoted(scene / "mesh.ply") + " --spots " +
                       quoted(scene / "spots.json") + " -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "classification.json"));
  EXPECT_EQ(report["selection"], "sffs");
  EXPECT_EQ(report["regions"], "marked");
  EXPECT_FALSE(report["features"].empty());
  EXPECT_GT(report["kappa"]["training"].get<double>(), 0.9);
  EXPECT_GT(report["kappa"]["cross_validation"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(report["svm"]["c"].get<double>(), 1.0);
  EXPECT_TRUE(report["problems"].empty()) << report["problems"];
  for (const char* stage :
       {"training_features", "selection", "training", "mesh_features", "prediction", "total"}) {
    EXPECT_TRUE(report["seconds"].contains(stage)) << stage;
  }
  const std::string labels = slurp(out / "classification.txt");
  EXPECT_EQ(lines(labels), report["vertices"].get<std::size_t>());
  EXPECT_EQ(std::size_t(std::count(labels.begin(), labels.end(), '1')),
            report["relief_vertices"].get<std::size_t>());
  const CliRun score = run("score --truth " + quoted(scene / "gt_labels.txt") + " --labels " +
                           quoted(out / "classification.txt"));
  ASSERT_EQ(score.code, 0) << score.err;
  EXPECT_EQ(run("info " + quoted(out / "classification.ply")).code, 0);
  EXPECT_TRUE(fs::exists(out / "decision_values.npy"));
  EXPECT_FALSE(report["proxy"]["used"].get<bool>());  // 6k vertices: coarser than 12 a period
  EXPECT_NE(report["proxy"]["reason"].get<std::string>().find("no finer than"), std::string::npos);
}

TEST_F(Cli, ClassifyReportsARadiusUnderHalfTheTexturePeriod) {
  const fs::path scene = dir_ / "bird";
  ASSERT_EQ(run("-q synth bird-dimples -o " + quoted(scene)).code, 0);  // 60k, period 4 mm
  const fs::path out = dir_ / "out";
  const CliRun r = run("classify " + quoted(scene / "mesh.ply") + " --spots " +
                       quoted(scene / "spots.json") + " -r 1.75 -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "classification.json"));
  EXPECT_NEAR(report["texture_period"]["period"].get<double>(), 4.0, 0.6);
  EXPECT_TRUE(report["texture_period"]["peaked"].get<bool>());
  ASSERT_EQ(report["problems"].size(), 1u);
  EXPECT_NE(report["problems"][0].get<std::string>().find("under half the texture period"),
            std::string::npos);
  EXPECT_NE(r.err.find("under half the texture period"), std::string::npos) << r.err;
}

TEST_F(Cli, ClassifyRefusesUnusableSpotsWithoutWritingAnything) {
  const fs::path scene = dir_ / "bird";
  ASSERT_EQ(run("-q synth bird-dimples --vertices 4000 -o " + quoted(scene)).code, 0);
  const auto spots = nlohmann::json::parse(slurp(scene / "spots.json"));
  auto write = [&](const std::string& name, const nlohmann::json& json) {
    std::ofstream(dir_ / name) << json.dump();
    return dir_ / name;
  };
  nlohmann::json one_class = spots;
  one_class["background"] = nlohmann::json::array();
  nlohmann::json overlap = spots;
  overlap["background"].push_back(spots["relief"][0]);
  nlohmann::json tiny = spots;
  tiny["relief"] = nlohmann::json::array({spots["relief"][0]});
  tiny["relief"][0]["radius"] = 2.0;  // a few vertices at this resolution
  const fs::path out = dir_ / "out";
  for (const auto& [file, expected] : {std::pair{write("one.json", one_class), "background"},
                                       std::pair{write("overlap.json", overlap), "both"},
                                       std::pair{write("tiny.json", tiny), "at least 10"}}) {
    const CliRun r = run("classify " + quoted(scene / "mesh.ply") + " --spots " + quoted(file) +
                         " -o " + quoted(out));
    EXPECT_EQ(r.code, 3) << file;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  // An enum option takes its names in any case, never the enum's numbers.
  for (const std::string select : {"best", "1"}) {
    const CliRun r =
        run("classify " + quoted(scene / "mesh.ply") + " --spots " + quoted(scene / "spots.json") +
            " --select " + select + " -o " + quoted(out));
    EXPECT_EQ(r.code, 2) << select;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("'" + select + "' is not one of {all,kappa,sffs}"), std::string::npos)
        << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(run("classify --help").out.find("--select ENUM:{all,kappa,sffs}=sffs"),
            std::string::npos);
}

TEST_F(Cli, KappaTablePrintsTheNineByNineGrid) {
  const fs::path scene = dir_ / "bird";
  ASSERT_EQ(run("-q synth bird-dimples --vertices 4000 -o " + quoted(scene)).code, 0);
  const std::string args =
      "kappa-table " + quoted(scene / "mesh.ply") + " --spots " + quoted(scene / "spots.json");
  const CliRun grid = run(args);
  ASSERT_EQ(grid.code, 0) << grid.err;
  EXPECT_NE(grid.out.find("homogeneity"), std::string::npos);
  EXPECT_NE(grid.out.find("Nd r/2"), std::string::npos);
  EXPECT_EQ(lines(grid.out), 2u * 11u + 1u);
  const CliRun json = run(args + " --json");
  ASSERT_EQ(json.code, 0) << json.err;
  const auto table = nlohmann::json::parse(json.out);
  ASSERT_EQ(table["features"].size(), 81u);
  EXPECT_EQ(table["features"][53]["name"], "F_69");  // id 9 (6 - 1) + (9 - 1)
  for (const auto& f : table["features"]) {
    EXPECT_LE(f["kappa_cv"].get<double>(), 1.0);
    EXPECT_GE(f["kappa_cv"].get<double>(), -1.0);
  }
}

TEST_F(Cli, ExtractCutsTheReliefOutAndReportsIt) {
  // At 15k vertices the default r (8 mean edge lengths, 6.6 mm) is too large for the figure's
  // texture, and the classification approach's contour leaves the relief (region kappa 0.52):
  // it says so instead of writing that relief.
  const fs::path coarse = dir_ / "coarse";
  ASSERT_EQ(run("-q synth figure-pits --vertices 15000 -o " + quoted(coarse)).code, 0);
  const CliRun refused =
      run("extract " + quoted(coarse / "mesh.ply") + " --spots " + quoted(coarse / "spots.json") +
          " --contour " + quoted(coarse / "contour.json") + " --method classify -o " +
          quoted(dir_ / "refused"));
  EXPECT_EQ(refused.code, 4) << refused.err;
  EXPECT_FALSE(fs::exists(dir_ / "refused" / "relief.ply"));
  // Its region lies less than h / 2 above the background beside it, or below it and no relief
  // on the reversed surface either ("not raised"), or along much of it no step stands beside it.
  const std::string reason =
      nlohmann::json::parse(slurp(dir_ / "refused" / "report.json"))["failure_reason"];
  EXPECT_TRUE(reason == "no step" || reason == "step missing" || reason == "not raised") << reason;
  const fs::path scene = dir_ / "figure";
  ASSERT_EQ(run("-q synth figure-pits --vertices 25000 -o " + quoted(scene)).code, 0);
  const fs::path out = dir_ / "out";
  const std::string inputs =
      quoted(scene / "mesh.ply") + " --spots " + quoted(scene / "spots.json");
  const CliRun r = run("extract " + inputs + " --contour " + quoted(scene / "contour.json") +
                       " --method classify -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* file : {"labels.txt", "boundary.json", "relief.ply", "background.ply",
                           "segmentation.ply", "snake.json", "report.json"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["relief_components"], 1);
  EXPECT_GT(report["relief_height"].get<double>(), 0);  // quality: the slow scene tests, at 60k
  EXPECT_TRUE(report["relief_height_estimated"].get<bool>());
  EXPECT_EQ(report["foot"]["max_shift"], 1.0);
  EXPECT_GE(report["foot"]["shift"].get<double>(), 0.0);
  EXPECT_EQ(report["wall"]["reach"], 4.0);
  EXPECT_GT(report["wall"]["snaxels"].get<int>(), 0);
  EXPECT_LE(report["wall"]["moved"].get<int>(), report["wall"]["off_wall"].get<int>());
  const auto snakes = nlohmann::json::parse(slurp(out / "snake.json"));
  for (const char* phase : {"coarse", "on_wall", "optimised", "final"}) {
    EXPECT_EQ(snakes[phase].size(), 1u) << phase;
  }
  const CliRun info = run("info --json " + quoted(out / "relief.ply"));
  ASSERT_EQ(info.code, 0) << info.err;
  const auto relief = nlohmann::json::parse(info.out);
  EXPECT_EQ(relief["components"], 1);
  EXPECT_EQ(relief["boundary_loops"], 1);
  const CliRun score = run("score --truth " + quoted(scene / "gt_labels.txt") + " --labels " +
                           quoted(out / "labels.txt") + " --mesh " + quoted(scene / "mesh.ply") +
                           " --truth-boundary " + quoted(scene / "gt_boundary.json") +
                           " --boundary " + quoted(out / "boundary.json"));
  ASSERT_EQ(score.code, 0) << score.err;
  // A contour far off the mesh, one on the bird scene's flat background away from the bird
  // (it collapses), and an open one that stops short of the border: exit 3 with one line
  // saying so, nothing written.
  const fs::path bird = dir_ / "bird";
  ASSERT_EQ(run("-q synth bird-dimples --vertices 15000 -o " + quoted(bird)).code, 0);
  const fs::path off = dir_ / "off.json", lost = dir_ / "lost.json", open = dir_ / "open.json";
  std::ofstream(off)
      << R"({"contours": [{"closed": true, "points": [[0,0,50],[10,0,50],[0,10,50]]}]})";
  std::ofstream(lost)
      << R"({"contours": [{"closed": true, "points": [[3,3,0],[9,3,0],[9,9,0],[3,9,0]]}]})";
  std::ofstream(open)
      << R"({"contours": [{"closed": false, "points": [[10,10,0],[30,12,0],[50,10,0]]}]})";
  for (const auto& [contour, expected] :
       {std::pair{off, "from the mesh"}, std::pair{lost, "collapsed"},
        std::pair{open, "its first point is"}}) {
    const fs::path nowhere = dir_ / ("out-" + contour.stem().string());
    const CliRun bad =
        run("extract " + quoted(bird / "mesh.ply") + " --spots " + quoted(bird / "spots.json") +
            " --contour " + quoted(contour) + " -o " + quoted(nowhere));
    EXPECT_EQ(bad.code, 3) << contour << bad.err;
    EXPECT_EQ(lines(bad.err), 1u) << bad.err;
    EXPECT_NE(bad.err.find(expected), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(nowhere));
  }
  // A contour round the right half of the bird, across its body and branch: the
  // classification approach finds relief labels along it and cannot vouch for a result
  // (exit 4 with the report; its labels cannot tell a contour across the relief from a false
  // relief patch on the background). The smoothing approach has no labels to tell.
  const fs::path across = dir_ / "across.json";
  std::ofstream(across)
      << R"({"contours": [{"closed": true, "points": [[50,4,0],[97,4,0],[97,66,0],[50,66,0]]}]})";
  const CliRun crossing =
      run("extract " + quoted(bird / "mesh.ply") + " --spots " + quoted(bird / "spots.json") +
          " --contour " + quoted(across) + " --method classify -o " + quoted(dir_ / "across"));
  EXPECT_EQ(crossing.code, 4) << crossing.err;
  EXPECT_EQ(lines(crossing.err), 1u) << crossing.err;
  EXPECT_NE(crossing.err.find("classified as relief"), std::string::npos) << crossing.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "across" / "report.json"))["failure_reason"],
            "contour on relief");
  EXPECT_FALSE(fs::exists(dir_ / "across" / "relief.ply"));
}

/// Writes `off` as the OFF file `source` with one triangle added: its new corners `extra`
/// (appended to the vertices) and, by index, `shared` corners of the source. Returns the
/// source's vertex count.
std::size_t add_triangle(const fs::path& source, const fs::path& off,
                         const std::vector<std::string>& extra,
                         const std::vector<std::size_t>& shared = {}) {
  std::istringstream in(slurp(source));
  std::string magic;
  std::size_t vertices = 0, faces = 0, edges = 0;
  in >> magic >> vertices >> faces >> edges;
  std::vector<std::string> rows;
  for (std::string row; std::getline(in, row);) {
    if (!row.empty()) rows.push_back(row);
  }
  EXPECT_EQ(rows.size(), vertices + faces);
  rows.insert(rows.begin() + std::ptrdiff_t(vertices), extra.begin(), extra.end());
  std::string triangle = "3";
  for (std::size_t v : shared) triangle += " " + std::to_string(v);
  for (std::size_t k = 0; k < extra.size(); ++k) triangle += " " + std::to_string(vertices + k);
  rows.push_back(triangle);
  std::ofstream file(off);
  file << "OFF\n" << vertices + extra.size() << " " << faces + 1 << " 0\n";
  for (const std::string& row : rows) file << row << "\n";
  return vertices;
}

std::vector<int> read_ints(const std::string& text) {
  std::istringstream in(text);
  return {std::istream_iterator<int>(in), std::istream_iterator<int>()};
}

TEST_F(Cli, ExtractLeavesALooseFragmentInTheBackground) {
  // The bird scene with a triangle of scan debris beside the plaque: no contour lies on it, so
  // it is background, and no speck either (nothing around it to join).
  const fs::path scene = dir_ / "bird", off = dir_ / "scene.off", debris = dir_ / "debris.off";
  ASSERT_EQ(run("-q synth bird-dimples --vertices 15000 -o " + quoted(scene)).code, 0);
  ASSERT_EQ(run("-q convert " + quoted(scene / "mesh.ply") + " " + quoted(off)).code, 0);
  const std::size_t vertices = add_triangle(off, debris, {"120 10 0", "121 10 0", "120 11 0"});
  const fs::path out = dir_ / "out";
  const CliRun r = run("-q extract " + quoted(debris) + " --contour " +
                       quoted(scene / "contour.json") + " --method smooth -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // no warning of extra parts
  const std::vector<int> label = read_ints(slurp(out / "labels.txt"));
  ASSERT_EQ(label.size(), vertices + 3);
  EXPECT_EQ(label[vertices] + label[vertices + 1] + label[vertices + 2], 0);
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["relief_components"], 1);
  EXPECT_EQ(report["speck_vertices"], 0);
}

TEST_F(Cli, PerVertexOutputsFollowTheInputsVertices) {
  // A triangle hung on the plaque's corner vertex 0 makes it non-manifold: the reader splits
  // it (one vertex added after the input's), and every per-vertex file still has one line or
  // row per input vertex.
  const fs::path scene = dir_ / "bird", off = dir_ / "scene.off", hung = dir_ / "hung.off";
  ASSERT_EQ(run("-q synth bird-dimples --vertices 15000 -o " + quoted(scene)).code, 0);
  ASSERT_EQ(run("-q convert " + quoted(scene / "mesh.ply") + " " + quoted(off)).code, 0);
  const std::size_t input = add_triangle(off, hung, {"-1 -1 0", "-2 -0.5 0"}, {0}) + 2;
  const nlohmann::json info = nlohmann::json::parse(run("info --json " + quoted(hung)).out);
  ASSERT_EQ(info["vertices"], input + 1);
  const CliRun extract =
      run("-q extract " + quoted(hung) + " --contour " + quoted(scene / "contour.json") +
          " --method smooth -o " + quoted(dir_ / "extract"));
  ASSERT_EQ(extract.code, 0) << extract.err;
  EXPECT_EQ(read_ints(slurp(dir_ / "extract" / "labels.txt")).size(), input);
  const CliRun classify = run("-q classify " + quoted(hung) + " --spots " +
                              quoted(scene / "spots.json") + " -o " + quoted(dir_ / "classify"));
  ASSERT_EQ(classify.code, 0) << classify.err;
  EXPECT_EQ(read_ints(slurp(dir_ / "classify" / "classification.txt")).size(), input);
  EXPECT_NE(slurp(dir_ / "classify" / "decision_values.npy").find(fmt::format("({}, 1)", input)),
            std::string::npos);
  const fs::path npy = dir_ / "features.npy";
  ASSERT_EQ(run("-q features " + quoted(hung) + " --features F_11 -o " + quoted(npy)).code, 0);
  EXPECT_NE(slurp(npy).find(fmt::format("({}, 1)", input)), std::string::npos);
  const nlohmann::json sidecar = nlohmann::json::parse(slurp(dir_ / "features.json"));
  EXPECT_EQ(sidecar["vertices"].size(), input);
}

// A band's two open contours and no spots: nothing checks which side of each the relief lies
// on, and the result says so (report.json problems and stderr); with the spots it does not.
TEST_F(Cli, ExtractSaysWhenNothingChecksTheSideOfOpenContours) {
  const fs::path band = dir_ / "band";
  ASSERT_EQ(run("-q synth band-grooves --vertices 8000 -o " + quoted(band)).code, 0);
  const std::string extract = "extract " + quoted(band / "mesh.ply") + " --contour " +
                              quoted(band / "contour.json") + " --method smooth";
  const CliRun bare = run(extract + " -o " + quoted(dir_ / "bare"));
  ASSERT_EQ(bare.code, 0) << bare.err;
  const auto report = nlohmann::json::parse(slurp(dir_ / "bare" / "report.json"));
  ASSERT_EQ(report["problems"].size(), 1u) << report["problems"];
  EXPECT_NE(report["problems"][0].get<std::string>().find("open contours and no training spots"),
            std::string::npos);
  EXPECT_NE(bare.err.find("open contours and no training spots"), std::string::npos);
  const CliRun spotted =
      run(extract + " --spots " + quoted(band / "spots.json") + " -o " + quoted(dir_ / "spots"));
  ASSERT_EQ(spotted.code, 0) << spotted.err;
  EXPECT_TRUE(nlohmann::json::parse(slurp(dir_ / "spots" / "report.json"))["problems"].empty());
}

TEST_F(Cli, ExtractBySmoothingFallsBackOnClassificationOrSaysWhyItFailed) {
  const fs::path figure = dir_ / "figure", lady = dir_ / "lady";
  ASSERT_EQ(run("-q synth figure-pits --vertices 15000 -o " + quoted(figure)).code, 0);
  ASSERT_EQ(run("-q synth lady-weak-step --vertices 15000 -o " + quoted(lady)).code, 0);
  const auto extract = [&](const fs::path& scene, const std::string& options, const fs::path& out) {
    return run("extract " + quoted(scene / "mesh.ply") + " --contour " +
               quoted(scene / "contour.json") + " " + options + " -o " + quoted(out));
  };
  // A clear step, no spots: the relief, and the smoothed mesh beside it.
  const fs::path smooth = dir_ / "smooth";
  const CliRun ok = extract(figure, "--method smooth", smooth);
  ASSERT_EQ(ok.code, 0) << ok.err;
  for (const char* file : {"labels.txt", "boundary.json", "relief.ply", "background.ply",
                           "segmentation.ply", "smoothed.ply", "snake.json", "report.json"}) {
    EXPECT_TRUE(fs::exists(smooth / file)) << file;
  }
  const auto report = nlohmann::json::parse(slurp(smooth / "report.json"));
  EXPECT_EQ(report["method"], "smooth");
  // No proxy, no -r: r is 8 mean edges of the mesh.
  EXPECT_NEAR(
      report["smoothing"]["radius"].get<double>() / report["proxy"]["input_edge"].get<double>(), 8,
      0.01);
  EXPECT_GT(report["smoothing"]["step_height"].get<double>(),
            1.5 * report["smoothing"]["texture_height"].get<double>());
  EXPECT_EQ(report["relief_components"], 1);
  EXPECT_TRUE(report["problems"].empty()) << report["problems"];
  // The weak step: smoothing says why it failed (exit 4, one line), writes its report and
  // smoothed mesh, and no relief.
  const fs::path failed = dir_ / "failed";
  // The folder first holds a whole earlier set (the figure's relief) and a temporary file a
  // killed run left: the failed run leaves neither beside its report.
  ASSERT_EQ(extract(figure, "--method smooth", failed).code, 0);
  std::ofstream(failed / ".labels.txt.tmp-abc123") << "partial";
  std::ofstream(failed / "notes.txt") << "the user's own file";
  const CliRun no = extract(lady, "--method smooth", failed);
  EXPECT_EQ(no.code, 4) << no.err;
  EXPECT_EQ(lines(no.err), 1u) << no.err;
  EXPECT_FALSE(fs::exists(failed / "relief.ply"));
  EXPECT_FALSE(fs::exists(failed / "labels.txt"));
  EXPECT_FALSE(fs::exists(failed / "boundary.json"));
  EXPECT_FALSE(fs::exists(failed / ".labels.txt.tmp-abc123"));
  EXPECT_TRUE(fs::exists(failed / "notes.txt"));  // not ours: left alone
  EXPECT_TRUE(fs::exists(failed / "smoothed.ply"));
  const auto why = nlohmann::json::parse(slurp(failed / "report.json"));
  EXPECT_EQ(why["method"], "none");
  EXPECT_NE(no.err.find(why["failure"].get<std::string>()), std::string::npos);
  // The reason by name, for a program to act on (the lady's step fails one of these checks).
  const std::string reason = why["failure_reason"];
  EXPECT_TRUE(reason == "unsettled" || reason == "no step" || reason == "step below texture")
      << reason;
  // Tried with 1.5 and 2.25 times r before it gave up, each run's reason in the report.
  const nlohmann::json& retries = why["smoothing"]["retries"];
  ASSERT_EQ(retries.size(), 2u) << why["smoothing"];
  const double r = why["smoothing"]["radius"];
  EXPECT_NEAR(retries[0]["radius"].get<double>(), 1.5 * r, 1e-9 * r);
  EXPECT_NEAR(retries[1]["radius"].get<double>(), 2.25 * r, 1e-9 * r);
  EXPECT_FALSE(retries[1]["failure_reason"].get<std::string>().empty());
  EXPECT_NE(no.err.find("runs with more smoothing"), std::string::npos) << no.err;
  EXPECT_TRUE(report["smoothing"]["retries"].empty());
  // With r given, r is what the user chose: no retries.
  const fs::path given = dir_ / "given";
  EXPECT_EQ(extract(lady, "--method smooth -r " + std::to_string(r), given).code, 4);
  EXPECT_TRUE(nlohmann::json::parse(slurp(given / "report.json"))["smoothing"]["retries"].empty());
  // auto with spots falls back on classification, and says why; without spots it cannot.
  const fs::path fallback = dir_ / "fallback";
  const CliRun classified =
      extract(lady, "--method auto --spots " + quoted(lady / "spots.json"), fallback);
  ASSERT_EQ(classified.code, 0) << classified.err;
  const auto used = nlohmann::json::parse(slurp(fallback / "report.json"));
  EXPECT_EQ(used["method"], "classify");
  EXPECT_EQ(used["fallback"], why["failure"]);
  EXPECT_EQ(used["fallback_reason"], why["failure_reason"]);
  // The classification as classify reports it.
  EXPECT_EQ(used["classification"]["selection"], "sffs");
  EXPECT_FALSE(used["classification"]["features"].empty());
  EXPECT_TRUE(used["classification"]["features"][0].contains("description"));
  EXPECT_TRUE(fs::exists(fallback / "relief.ply"));
  EXPECT_EQ(extract(lady, "--method auto", dir_ / "auto").code, 4);
  const CliRun no_spots = extract(lady, "--method classify", dir_ / "classify");
  EXPECT_EQ(no_spots.code, 3);
  EXPECT_NE(no_spots.err.find("needs --spots"), std::string::npos) << no_spots.err;
  EXPECT_EQ(extract(lady, "--method smooth --smooth-iterations 0", dir_ / "zero").code, 2);
  // Values no mesh of this size can use are refused at once (they took minutes or ran out of
  // memory): a relief height beyond the mesh's extent, more smoothing than blurs the whole
  // mesh; a wall reach beyond the mesh only walks across it.
  for (const char* option : {"--relief-height 1e9", "--smooth-iterations 1000000000"}) {
    const CliRun huge = extract(figure, std::string("--method smooth ") + option, dir_ / "huge");
    EXPECT_EQ(huge.code, 3) << option << ": " << huge.err;
    EXPECT_EQ(lines(huge.err), 1u) << huge.err;
  }
  EXPECT_EQ(extract(figure, "--method smooth --wall-reach 1e9", dir_ / "far").code, 0);
}

TEST_F(Cli, ReliefBaseWritesTheReliefItsBaseAndItsHeights) {
  // 20k vertices: 5 a period of the dimples, enough to measure it.
  const fs::path scene = dir_ / "bird", out = dir_ / "base";
  ASSERT_EQ(run("-q synth bird-dimples --vertices 20000 -o " + quoted(scene)).code, 0);
  const std::string mesh = quoted(scene / "mesh.ply");
  const CliRun r = run("-q relief-base " + mesh + " --labels " + quoted(scene / "gt_labels.txt") +
                       " -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* file : {"relief.ply", "base.ply", "filled.ply", "height.npy", "heightmap.png",
                           "heightmap_mask.png", "heightmap_preview.png", "heightmap.npy"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  // The plane's base flattens without distortion; the PNG's range is the heights'.
  const nlohmann::json map = nlohmann::json::parse(slurp(out / "heightmap.json"));
  EXPECT_NEAR(map["distortion"]["conformal_max"].get<double>(), 1, 1e-3);
  EXPECT_GT(map["width"].get<int>(), map["height"].get<int>());  // the bird is wider than tall
  EXPECT_NEAR(map["png_range"]["65535"].get<double>(), 2.4, 0.3);
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_TRUE(report["texture_period"]["measured"].get<bool>());
  EXPECT_NEAR(report["texture_period"]["value"].get<double>(), 4.0, 1.0);  // the dimples' 4 mm
  EXPECT_NEAR(report["height"]["max"].get<double>(), 2.4, 0.3);            // h = 2.4 mm
  const BuiltMesh relief = read_mesh(out / "relief.ply"), base = read_mesh(out / "base.ply");
  EXPECT_EQ(relief.mesh.n_faces(), report["relief"]["faces"].get<std::size_t>());
  EXPECT_EQ(base.mesh.n_faces(), relief.mesh.n_faces());
  EXPECT_EQ(read_mesh(out / "filled.ply").mesh.n_vertices(),
            read_mesh(scene / "mesh.ply").mesh.n_vertices());
  // extract --base writes the same next to its relief, the base under extract's own relief.ply.
  const fs::path both = dir_ / "both";
  const CliRun x =
      run("-q extract " + mesh + " --spots " + quoted(scene / "spots.json") + " --contour " +
          quoted(scene / "contour.json") + " --base -o " + quoted(both));
  ASSERT_EQ(x.code, 0) << x.err;
  const nlohmann::json extracted = nlohmann::json::parse(slurp(both / "report.json"));
  EXPECT_NEAR(extracted["base"]["height"]["max"].get<double>(), 2.4, 0.3);
  EXPECT_EQ(read_mesh(both / "base.ply").mesh.n_faces(),
            read_mesh(both / "relief.ply").mesh.n_faces());
  EXPECT_TRUE(fs::exists(both / "heightmap.png"));
  // Labels that do not fit the mesh: one line naming the file, exit 3, no report.
  std::ofstream(dir_ / "short.txt") << "0\n1\n";
  const CliRun bad = run("relief-base " + mesh + " --labels " + quoted(dir_ / "short.txt") +
                         " -o " + quoted(dir_ / "bad"));
  EXPECT_EQ(bad.code, 3) << bad.err;
  EXPECT_EQ(lines(bad.err), 1u) << bad.err;
  EXPECT_NE(bad.err.find("short.txt: 2 labels"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "report.json"));
}

TEST_F(Cli, TransferPlacesTheReliefOnAnotherSurface) {
  const fs::path scene = dir_ / "bird", maps = dir_ / "maps", out = dir_ / "moved";
  ASSERT_EQ(run("-q synth bird-dimples --vertices 20000 -o " + quoted(scene)).code, 0);
  ASSERT_EQ(run("-q relief-base " + quoted(scene / "mesh.ply") + " --labels " +
                quoted(scene / "gt_labels.txt") + " -o " + quoted(maps))
                .code,
            0);
  const fs::path target = dir_ / "cylinder.obj";
  write_mesh(target, make_cylinder({.radius = 60, .length = 100, .around = 240, .along = 50}));
  const CliRun r = run("-q transfer " + quoted(maps) + " --onto " + quoted(target) +
                       " --at 62,0,50 --rotate 10 --height-scale 1.5 -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_NEAR(report["anchor"][0].get<double>(), 60, 1e-9);
  EXPECT_GT(report["added_vertices"].get<std::size_t>(), 1000u);
  const BuiltMesh moved = read_mesh(out / "mesh.ply");
  EXPECT_EQ(moved.mesh.n_vertices(), report["vertices"].get<std::size_t>());
  EXPECT_EQ(lines(slurp(out / "labels.txt")), moved.mesh.n_vertices());
  // The relief stands 1.5 times as high on the cylinder: relief-base measures it there.
  const CliRun back =
      run("-q relief-base " + quoted(out / "mesh.ply") + " --labels " + quoted(out / "labels.txt") +
          " --texture-period 4 -o " + quoted(dir_ / "back"));
  ASSERT_EQ(back.code, 0) << back.err;
  const nlohmann::json again = nlohmann::json::parse(slurp(dir_ / "back" / "report.json"));
  EXPECT_NEAR(again["height"]["max"].get<double>(), 1.5 * 2.4, 0.5);
  // Bad input: one line naming the fault, exit 3, nothing written.
  const auto refused = [&](const std::string& args, const std::string& words) {
    const CliRun bad = run("transfer " + args + " -o " + quoted(dir_ / "bad"));
    EXPECT_EQ(bad.code, 3) << args << ": " << bad.err;
    EXPECT_EQ(lines(bad.err), 1u) << bad.err;
    EXPECT_NE(bad.err.find(words), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad" / "report.json"));
  };
  refused(quoted(maps) + " --onto " + quoted(target) + " --at 200,0,50", "farther than 5%");
  refused(quoted(scene) + " --onto " + quoted(target) + " --at 60,0,50", "heightmap.json");
  std::ofstream(dir_ / "heightmap.npy", std::ios::binary) << "\x93NUMPY\x01";
  fs::copy_file(maps / "heightmap.json", dir_ / "heightmap.json");
  refused(quoted(dir_) + " --onto " + quoted(target) + " --at 60,0,50", "heightmap.npy");
  // A header of two million bytes (the shape's digits) crashed the reader's regular
  // expressions.
  const std::string header =
      "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::string(2000000, '1') + ")}";
  std::string npy("\x93NUMPY\x02\x00", 8);
  for (int k = 0; k < 4; ++k) npy.push_back(char(header.size() >> (8 * k) & 0xff));
  std::ofstream(dir_ / "heightmap.npy", std::ios::binary) << npy << header;
  refused(quoted(dir_) + " --onto " + quoted(target) + " --at 60,0,50", "a header of 2000053");
}

TEST_F(Cli, RemeshWritesLevelsMapsAndAReport) {
  const fs::path mesh = test::data_dir() / "meshes" / "fandisk.off", out = dir_ / "fs";
  const CliRun r =
      run("-q remesh " + quoted(mesh) + " --faces 800 --levels 2 -w 0.06 -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  ASSERT_EQ(report["levels"].size(), 3u);
  EXPECT_EQ(report["parameters"]["sensitivity"], 0.06);
  // --normals auto names what it chose: 12,946 input faces are over 16 times the 800 asked.
  EXPECT_EQ(report["parameters"]["normals"], "patch");
  const double side = 0.5 * report["levels"][0]["mean_edge_length"].get<double>();
  EXPECT_NEAR(report["parameters"]["patch_radius"].get<double>(), side, 0.2 * side);
  const std::size_t input_faces = report["input"]["faces"];
  for (std::size_t l = 0; l < 3; ++l) {
    const nlohmann::json& level = report["levels"][l];
    const std::size_t faces = level["faces"];
    EXPECT_NEAR(double(faces), 800.0 * double(1 << (2 * l)), 60.0 * double(1 << (2 * l)));
    EXPECT_GT(level["quality_r6"]["mean"].get<double>(), 0.9);
    EXPECT_LE(level["hausdorff"].get<double>(),
              1.05 * report["levels"][0]["hausdorff"].get<double>());
    EXPECT_GT(level["map_agreement"].get<double>(), 0.9);
    const std::string n = std::to_string(l);
    EXPECT_EQ(lines(slurp(out / ("level" + n + "_to_input.txt"))), faces);
    EXPECT_EQ(lines(slurp(out / ("input_to_level" + n + ".txt"))), input_faces);
    if (l > 0) {
      EXPECT_EQ(lines(slurp(out / ("level" + n + "_parents.txt"))), faces);
    }
    const CliRun info = run("info --json " + quoted(out / ("level" + n + ".ply")));
    ASSERT_EQ(info.code, 0) << info.err;
    EXPECT_EQ(nlohmann::json::parse(info.out)["faces"], faces);
  }
  EXPECT_FALSE(fs::exists(out / "level0_parents.txt"));
  // Again with no finer level: the folder holds this run's set alone (level 1 and 2's files,
  // which referred to the old level 0, are gone).
  ASSERT_EQ(run("-q remesh " + quoted(mesh) + " --faces 600 -o " + quoted(out)).code, 0);
  EXPECT_TRUE(fs::exists(out / "level0.ply"));
  for (const char* old :
       {"level1.ply", "level2_parents.txt", "input_to_level1.txt", "level2_to_input.txt"}) {
    EXPECT_FALSE(fs::exists(out / old)) << old;
  }
}

TEST_F(Cli, RemeshRefusesBadInputWithoutWritingAnything) {
  const fs::path out = dir_ / "fs";
  const fs::path bad = *fs::directory_iterator(test::test_data_dir() / "malformed");
  CliRun r = run("remesh " + quoted(bad) + " --faces 100 -o " + quoted(out));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  r = run("remesh " + quoted(test::data_dir() / "meshes" / "fandisk.off") + " --faces 99 -o " +
          quoted(out));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  // NaN passed the range checks of -w and --weights.
  const std::string fandisk = quoted(test::data_dir() / "meshes" / "fandisk.off");
  EXPECT_EQ(run("remesh " + fandisk + " --faces 500 -w nan -o " + quoted(out)).code, 2);
  EXPECT_EQ(run("partition " + fandisk + " -k 3 --weights nan,0.1 -o " + quoted(out)).code, 2);
  // A 10 x 10 grid scaled by 1e200: the remesher's squared lengths overflowed (a crash); its
  // coordinates are refused at load.
  const fs::path huge = dir_ / "huge.off";
  {
    std::ofstream off(huge);
    off << "OFF\n100 162 0\n";
    for (int y = 0; y < 10; ++y) {
      for (int x = 0; x < 10; ++x) off << x << "e200 " << y << "e200 0\n";
    }
    for (int y = 0; y < 9; ++y) {
      for (int x = 0; x < 9; ++x) {
        const int v = 10 * y + x;
        off << "3 " << v << " " << v + 1 << " " << v + 11 << "\n3 " << v << " " << v + 11 << " "
            << v + 10 << "\n";
      }
    }
  }
  const std::vector<std::pair<std::string, std::string>> commands{
      {"remesh", " --faces 100 -o " + quoted(out)},
      {"partition", " -k 2 -o " + quoted(out)},
      {"info", ""}};
  for (const auto& [command, options] : commands) {
    r = run(command + " " + quoted(huge) + options);
    EXPECT_EQ(r.code, 3) << command << ": " << r.err;
    EXPECT_NE(r.err.find("whose squares overflow"), std::string::npos) << r.err;
  }
  // A triangle soup remeshed to its own face count and partitioned into one-face parts; it is
  // refused with the command that welds it, after which it remeshes.
  const fs::path soup = dir_ / "soup.off";
  {
    std::ofstream off(soup);
    off << "OFF\n" << 3 * 162 << " 162 0\n";
    for (int y = 0; y < 9; ++y) {
      for (int x = 0; x < 9; ++x) {
        for (const auto& [a, b] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}}) {
          off << x + a << " " << y + b << " " << 0.1 * ((x + a) * (y + b) % 3) << "\n";
        }
      }
    }
    for (int f = 0; f < 162; ++f)
      off << "3 " << 3 * f << " " << 3 * f + 1 << " " << 3 * f + 2 << "\n";
  }
  r = run("remesh " + quoted(soup) + " --faces 200 -o " + quoted(out));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("triangle soup"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("reliefseg convert --weld"), std::string::npos) << r.err;
  EXPECT_EQ(run("partition " + quoted(soup) + " -k 2 -o " + quoted(out)).code, 3);
  EXPECT_FALSE(fs::exists(out));
  const fs::path welded = dir_ / "welded.ply";
  ASSERT_EQ(run("convert --weld " + quoted(soup) + " " + quoted(welded)).code, 0);
  r = run("remesh " + quoted(welded) + " --faces 200 -o " + quoted(dir_ / "welded"));
  EXPECT_EQ(r.code, 0) << r.err;
  // Face counts within the options' ranges that would need tens of GB: refused at once.
  for (const char* options : {"remesh --faces 50000000", "remesh --faces 100000 --levels 4",
                              "partition -k 3 --faces 10000000"}) {
    r = run(std::string(options) + " " + fandisk + " -o " + quoted(out));
    EXPECT_EQ(r.code, 3) << options << ": " << r.err;
    EXPECT_EQ(errors(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("add no detail"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, PartitionWritesSegmentationTreeAndReport) {
  const fs::path psb = test::data_dir() / "psb-dev", mesh = psb / "off" / "241.off";
  const fs::path out = dir_ / "parts";
  const CliRun r = run("-q partition " + quoted(mesh) + " -k 5 --seed 3 -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::string seg = slurp(out / "faces.seg");
  EXPECT_EQ(lines(seg), 6952u);
  const nlohmann::json tree = nlohmann::json::parse(slurp(out / "hierarchy.json"));
  EXPECT_EQ(tree["regions"][0]["children"].size(), 5u);
  EXPECT_EQ(tree["regions"][0]["segmented_on_fs_level"], 0);
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["parts"], 5);
  EXPECT_EQ(report["parameters"]["k"], 5);
  EXPECT_EQ(report["parameters"]["seed"], 3);
  EXPECT_GT(report["seconds"]["partition"].get<double>(), 0);
  const CliRun info = run("info --json " + quoted(out / "segmentation.ply"));
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["faces"], 6952);
  // Scored with the benchmark's tool against two of the people's segmentations.
  const CliRun score =
      run("score-parts --json " + quoted(mesh) + " --labels " + quoted(out / "faces.seg") +
          " --truth " + quoted(psb / "seg" / "241" / "241_0.seg") + " --truth " +
          quoted(psb / "seg" / "241" / "241_1.seg"));
  ASSERT_EQ(score.code, 0) << score.err;
  EXPECT_LT(nlohmann::json::parse(score.out)["average"]["rand_index"].get<double>(), 0.2);
  // Deterministic for a seed.
  ASSERT_EQ(
      run("-q partition " + quoted(mesh) + " -k 5 --seed 3 -o " + quoted(dir_ / "again")).code, 0);
  EXPECT_EQ(slurp(dir_ / "again" / "faces.seg"), seg);
  // Without -k the count is chosen.
  ASSERT_EQ(run("-q partition " + quoted(mesh) + " --auto-k -o " + quoted(dir_ / "auto")).code, 0);
  const int parts = nlohmann::json::parse(slurp(dir_ / "auto" / "report.json"))["parts"];
  EXPECT_GE(parts, 2);
  EXPECT_LE(parts, 10);
}

TEST_F(Cli, PartitionCountsThePartsThatHoldInputFaces) {
  // One input triangle, two leaves on its (finer) FS mesh: only one can hold the face.
  const fs::path mesh = dir_ / "triangle.off", out = dir_ / "parts";
  std::ofstream(mesh) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const CliRun r = run("-q partition " + quoted(mesh) + " -k 2 -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(slurp(out / "faces.seg")), 1u);
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["parts"], 1);
  // Fewer parts than -k asked for is said (it was written silently), even with -q.
  ASSERT_EQ(report["problems"].size(), 1u);
  EXPECT_NE(report["problems"][0].get<std::string>().find("1 parts hold input faces, of the 2"),
            std::string::npos);
  EXPECT_NE(r.err.find("of the 2 asked for"), std::string::npos) << r.err;
  const nlohmann::json tree = nlohmann::json::parse(slurp(out / "hierarchy.json"));
  ASSERT_EQ(tree["regions"][0]["children"].size(), 2u);
  std::size_t faces = 0;
  for (const nlohmann::json& region : tree["regions"]) faces += region.value("input_faces", 0u);
  EXPECT_EQ(faces, 1u);
}

TEST_F(Cli, SynthTextureScenesGiveAPerFaceTruthForPartition) {
  for (const auto& [scene, parts] : {std::pair<std::string, int>{"texture-bands", 3},
                                     std::pair<std::string, int>{"grooved-letters", 4}}) {
    const fs::path out = dir_ / scene;
    ASSERT_EQ(run("-q synth " + scene + " --vertices 3000 -o " + quoted(out)).code, 0);
    const CliRun info = run("info --json " + quoted(out / "mesh.ply"));
    ASSERT_EQ(info.code, 0) << info.err;
    const std::size_t faces = nlohmann::json::parse(info.out)["faces"];
    const std::string truth = slurp(out / "gt_faces.seg");
    EXPECT_EQ(lines(truth), faces);
    for (int part = 0; part < parts; ++part) {
      EXPECT_NE(truth.find(std::to_string(part) + "\n"), std::string::npos) << scene;
    }
    EXPECT_EQ(truth.find(std::to_string(parts) + "\n"), std::string::npos) << scene;
    EXPECT_EQ(nlohmann::json::parse(slurp(out / "scene.json"))["scene"], scene);
    EXPECT_NE(run("synth --list").out.find(scene), std::string::npos);
  }
}

TEST_F(Cli, PartitionSamplesTheTextureOnTheInputWithAFloor) {
  const fs::path scene = dir_ / "letters";
  ASSERT_EQ(run("-q synth grooved-letters --vertices 6000 -o " + quoted(scene)).code, 0);
  const fs::path out = dir_ / "letter-parts";
  const CliRun r =
      run("-q partition " + quoted(scene / "mesh.ply") +
          " -k 4 --faces 2000 --texture-samples Input --texture-floor 2 -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["parameters"]["texture_samples"], "input");
  EXPECT_EQ(report["parameters"]["texture_floor"], 2.0);
  EXPECT_EQ(report["parts"], 4);
  for (const std::string args : {"--texture-samples faces", "--texture-floor -1"}) {
    const CliRun bad = run("partition " + quoted(scene / "mesh.ply") + " " + args + " -o " +
                           quoted(dir_ / "refused"));
    EXPECT_EQ(bad.code, 2) << args << ": " << bad.err;
    EXPECT_EQ(lines(bad.err), 1u) << bad.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "refused"));
}

TEST_F(Cli, PartitionRefusesContradictoryOptionsAndBadInput) {
  const std::string mesh = quoted(test::data_dir() / "psb-dev" / "off" / "241.off");
  const fs::path out = dir_ / "parts";
  for (const std::string args :
       {"-k 3 --auto-k", "--weights 0.9,0.5", "--weights 0.5", "--levels 0", "--faces 50"}) {
    const CliRun r = run("partition " + mesh + " " + args + " -o " + quoted(out));
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
  }
  const CliRun many = run("-q partition " + mesh + " -k 900 --faces 500 -o " + quoted(out));
  EXPECT_EQ(many.code, 3) << many.err;
  EXPECT_EQ(lines(many.err), 1u) << many.err;
  const fs::path bad = *fs::directory_iterator(test::test_data_dir() / "malformed");
  const CliRun malformed = run("partition " + quoted(bad) + " -o " + quoted(out));
  EXPECT_EQ(malformed.code, 3) << malformed.err;
  EXPECT_EQ(lines(malformed.err), 1u) << malformed.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, ScorePartsOnTheBenchmark) {
  const fs::path psb = test::data_dir() / "psb-dev";
  const std::string seg = quoted(psb / "seg" / "21" / "21_0.seg");
  const CliRun self = run("score-parts --json " + quoted(psb / "off" / "21.off") + " --labels " +
                          seg + " --truth " + seg);
  ASSERT_EQ(self.code, 0) << self.err;
  const auto j = nlohmann::json::parse(self.out);
  EXPECT_EQ(j["average"]["rand_index"].get<double>(), 0.0);
  const CliRun wrong =
      run("score-parts " + quoted(psb / "off" / "1.off") + " --labels " + seg + " --truth " + seg);
  EXPECT_EQ(wrong.code, 3);  // model 21's labels do not fit model 1
  // A quad mesh, as partition takes it: one label per quad (score-parts refused polygons).
  const fs::path quads = dir_ / "quads.off", halves = dir_ / "halves.seg", rows = dir_ / "rows.seg";
  {
    std::ofstream off(quads), by_half(halves), by_row(rows);
    off << "OFF\n16 9 0\n";
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 4; ++x) off << x << " " << y << " 0\n";
    }
    for (int y = 0; y < 3; ++y) {
      for (int x = 0; x < 3; ++x) {
        const int v = 4 * y + x;
        off << "4 " << v << " " << v + 1 << " " << v + 5 << " " << v + 4 << "\n";
        by_half << (x < 2) << "\n";
        by_row << (y < 2) << "\n";
      }
    }
  }
  const CliRun same = run("score-parts --json " + quoted(quads) + " --labels " + quoted(halves) +
                          " --truth " + quoted(halves));
  ASSERT_EQ(same.code, 0) << same.err;
  EXPECT_EQ(nlohmann::json::parse(same.out)["average"]["rand_index"].get<double>(), 0.0);
  const CliRun other = run("score-parts --json " + quoted(quads) + " --labels " + quoted(halves) +
                           " --truth " + quoted(rows));
  ASSERT_EQ(other.code, 0) << other.err;
  EXPECT_GT(nlohmann::json::parse(other.out)["average"]["rand_index"].get<double>(), 0.2);
}

}  // namespace
}  // namespace reliefseg
