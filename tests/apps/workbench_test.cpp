// The workbench's API (docs/workbench.md) through cpp-httplib's client against a server on a
// free port, in-process: every endpoint, the error paths, the size limit, traversal attempts,
// sessions apart, concurrent jobs, a full queue and cancelling.
#include "workbench.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "reliefseg/core/annotations.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/io.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/eval/label_scores.h"
#include "reliefseg/synth/relief_scene.h"

// Last: it includes <resolv.h>, whose macro _res breaks Eigen's headers.
#include <httplib.h>

namespace reliefseg::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// A synthetic scene (bird on dimples, 6000 vertices) in a data folder, with its spots and
/// contours as the page would send them, and the same scene at 60,000 vertices (large.ply) for
/// jobs long enough to cancel.
struct SceneFiles {
  SceneFiles()
      : dir(fs::temp_directory_path() / ("reliefseg-workbench-" + std::to_string(::getpid()))) {
    fs::create_directories(dir / "data" / "scene");
    fs::create_directories(dir / "outside");
    ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 6000});
    write_mesh(dir / "data" / "scene" / "mesh.ply", scene.mesh);
    write_mesh(dir / "outside" / "secret.ply", scene.mesh);
    write_mesh(dir / "data" / "large.ply",
               make_scene(find_scene("bird-dimples"), {.vertices = 60000}).mesh);
    write_spots(dir / "spots.json", scene.spots);
    write_curves(dir / "contour.json", scene.contours);
    write_labels(dir / "truth.txt", std::vector<int>(scene.labels.begin(), scene.labels.end()));
    spots = json::parse(read_file(dir / "spots.json"));
    contour = json::parse(read_file(dir / "contour.json"));
    vertices = scene.mesh.n_vertices();
    faces = scene.mesh.n_faces();
  }
  ~SceneFiles() { fs::remove_all(dir); }
  fs::path dir;
  json spots, contour;
  std::size_t vertices = 0, faces = 0;
};

const SceneFiles& scene_files() {
  static const SceneFiles files;
  return files;
}

/// A workbench serving on a free port from a thread, stopped at the end.
class Served {
 public:
  explicit Served(WorkbenchOptions options) : workbench_(with_defaults(std::move(options))) {
    thread_ = std::thread([this] { workbench_.serve(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", workbench_.port());
    client_->set_read_timeout(120, 0);
    for (int i = 0; i < 200 && !client_->Get("/api/meshes"); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  ~Served() {
    workbench_.stop();
    thread_.join();
  }
  httplib::Client& client() { return *client_; }

  /// A new session's id.
  std::string session() {
    auto res = client_->Post("/api/sessions", "", "application/json");
    EXPECT_TRUE(res && res->status == 201);
    return json::parse(res->body)["session"];
  }
  /// A session with the scene's mesh open.
  std::string session_with_mesh() {
    const std::string s = session();
    auto res = post("/api/sessions/" + s + "/open", {{"name", "scene/mesh.ply"}});
    EXPECT_EQ(res->status, 200) << res->body;
    return s;
  }
  httplib::Result post(const std::string& path, const json& body) {
    return client_->Post(path, body.dump(), "application/json");
  }
  /// Submits a job and waits for it to finish; returns its last state.
  json run(const std::string& session, const json& request) {
    auto res = post("/api/sessions/" + session + "/jobs", request);
    EXPECT_EQ(res->status, 202) << res->body;
    return wait(session, json::parse(res->body)["id"]);
  }
  json wait(const std::string& session, const std::string& job) {
    for (int i = 0; i < 12000; ++i) {
      auto res = client_->Get("/api/sessions/" + session + "/jobs/" + job);
      const json j = json::parse(res->body);
      if (j["state"] != "queued" && j["state"] != "running") return j;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << "job " << job << " did not finish";
    return {};
  }

 private:
  static WorkbenchOptions with_defaults(WorkbenchOptions o) {
    o.port = 0;
    if (o.data_dir.empty()) o.data_dir = scene_files().dir / "data";
    return o;
  }
  Workbench workbench_;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
};

std::string error_of(const httplib::Result& res) {
  return json::parse(res->body).value("error", "");
}

TEST(Workbench, ServesThePageAndListsTheMeshes) {
  Served served({});
  auto page = served.client().Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<script type=\"module\" src=\"app.js\">"), std::string::npos);
  auto app = served.client().Get("/app.js");
  EXPECT_EQ(app->get_header_value("Content-Type"), "text/javascript");
  EXPECT_GT(app->body.size(), 100'000u);  // three.js bundled in
  const json meshes = json::parse(served.client().Get("/api/meshes")->body);
  EXPECT_EQ(meshes["meshes"], json::array({"large.ply", "scene/mesh.ply"}));
}

TEST(Workbench, OpensAListedMeshAndSendsItAsBinary) {
  Served served({});
  const std::string s = served.session();
  auto before = served.client().Get("/api/sessions/" + s + "/mesh");
  EXPECT_EQ(before->status, 409);
  auto res = served.post("/api/sessions/" + s + "/open", {{"name", "scene/mesh.ply"}});
  ASSERT_EQ(res->status, 200) << res->body;
  const json info = json::parse(res->body);
  EXPECT_EQ(info["vertices"], scene_files().vertices);
  EXPECT_EQ(info["name"], "scene/mesh.ply");
  auto mesh = served.client().Get("/api/sessions/" + s + "/mesh");
  ASSERT_EQ(mesh->status, 200);
  const std::string& b = mesh->body;
  ASSERT_EQ(b.size(), 16 + 12 * scene_files().vertices + 12 * scene_files().faces);
  EXPECT_EQ(b.substr(0, 8), "RSMESH01");
  std::uint32_t nv = 0, nf = 0, corner = 0;
  std::memcpy(&nv, b.data() + 8, 4);
  std::memcpy(&nf, b.data() + 12, 4);
  EXPECT_EQ(nv, scene_files().vertices);
  EXPECT_EQ(nf, scene_files().faces);
  for (std::size_t i = 0; i < 3 * std::size_t(nf); ++i) {
    std::memcpy(&corner, b.data() + 16 + 12 * std::size_t(nv) + 4 * i, 4);
    ASSERT_LT(corner, nv);
  }
}

TEST(Workbench, OpensNoPathThatIsNotListed) {
  Served served({});
  const std::string s = served.session();
  for (const std::string& name : std::vector<std::string>{
           "../outside/secret.ply", "/etc/passwd", "scene/../../outside/secret.ply",
           scene_files().dir.string() + "/outside/secret.ply", ""}) {
    auto res = served.post("/api/sessions/" + s + "/open", {{"name", name}});
    EXPECT_EQ(res->status, 404) << name;
  }
  auto upload = served.client().Post("/api/sessions/" + s + "/upload?name=../../x.off",
                                     "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                                     "application/octet-stream");
  EXPECT_EQ(upload->status, 200);  // the name's folders are dropped; nothing is written
  EXPECT_FALSE(fs::exists(scene_files().dir / "x.off"));
  auto file = served.client().Get("/api/sessions/" + s + "/jobs/" + std::string(32, '0') +
                                  "/files/..%2F..%2Fspots.json");
  EXPECT_EQ(file->status, 404);
}

TEST(Workbench, UploadsAMeshAndRefusesABrokenOneWithTheLibrarysMessage) {
  WorkbenchOptions options;
  options.upload_limit = 4096;
  Served served(options);
  const std::string s = served.session();
  auto good = served.client().Post("/api/sessions/" + s + "/upload?name=tri.off",
                                   "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                                   "application/octet-stream");
  ASSERT_EQ(good->status, 200) << good->body;
  EXPECT_EQ(json::parse(good->body)["faces"], 1);
  auto broken = served.client().Post("/api/sessions/" + s + "/upload?name=bad.off",
                                     "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n",
                                     "application/octet-stream");
  EXPECT_EQ(broken->status, 400);
  EXPECT_NE(error_of(broken).find("bad.off"), std::string::npos) << broken->body;
  auto unknown = served.client().Post("/api/sessions/" + s + "/upload?name=mesh.xyz", "x",
                                      "application/octet-stream");
  EXPECT_EQ(unknown->status, 400);
  auto large = served.client().Post("/api/sessions/" + s + "/upload?name=big.off",
                                    std::string(5000, ' '), "application/octet-stream");
  EXPECT_EQ(large->status, 413);
  // the session still holds the good mesh
  const json state = json::parse(served.client().Get("/api/sessions/" + s)->body);
  EXPECT_EQ(state["mesh"]["name"], "tri.off");
}

TEST(Workbench, RefusesBadJobsWithTheLibrarysMessage) {
  Served served({});
  const std::string s = served.session_with_mesh();
  const std::string jobs = "/api/sessions/" + s + "/jobs";
  const SceneFiles& f = scene_files();
  EXPECT_EQ(served.post(jobs, {{"kind", "paint"}})->status, 400);
  EXPECT_EQ(served.post(jobs, {{"kind", "classify"}})->status, 400);  // no spots
  EXPECT_EQ(served.post(jobs, {{"kind", "remesh"}, {"options", {{"faces", 10}}}})->status, 400);
  EXPECT_EQ(served.post(jobs, {{"kind", "partition"}, {"options", {{"colour", 1}}}})->status, 400);
  auto method = served.post(
      jobs, {{"kind", "extract"}, {"contour", f.contour}, {"options", {{"method", "guess"}}}});
  EXPECT_EQ(method->status, 400);
  EXPECT_NE(error_of(method).find("auto"), std::string::npos);
  json off = f.spots;
  off["relief"][0]["center"] = {500, 500, 500};
  auto spots = served.post(jobs, {{"kind", "classify"}, {"spots", off}});
  EXPECT_EQ(spots->status, 400);
  EXPECT_NE(error_of(spots).find("relief spot 0"), std::string::npos) << spots->body;
  auto one_point = served.post(
      jobs, {{"kind", "extract"},
             {"contour", {{"contours", {{{"closed", true}, {"points", {{50, 35, 0}}}}}}}}});
  EXPECT_EQ(one_point->status, 400);
  EXPECT_NE(error_of(one_point).find("contour"), std::string::npos) << one_point->body;
  EXPECT_EQ(served.client().Post(jobs, "{not json", "application/json")->status, 400);
  auto no_mesh =
      served.post("/api/sessions/" + served.session() + "/jobs", {{"kind", "partition"}});
  EXPECT_EQ(no_mesh->status, 409);
  EXPECT_EQ(served.client().Get("/api/sessions/" + std::string(32, 'a'))->status, 404);
}

TEST(Workbench, JoinsAContoursPointsByPathsOnTheSurface) {
  Served served({});
  const std::string s = served.session_with_mesh();
  const SceneFiles& f = scene_files();
  auto res =
      served.client().Post("/api/sessions/" + s + "/paths", f.contour.dump(), "application/json");
  ASSERT_EQ(res->status, 200) << res->body;
  const json paths = json::parse(res->body)["contours"];
  ASSERT_EQ(paths.size(), f.contour["contours"].size());
  const BuiltMesh mesh = read_mesh(f.dir / "data" / "scene" / "mesh.ply");
  const ClosestPointQuery surface(mesh.mesh);
  const double edge = mean_edge_length(mesh.mesh);
  auto point = [](const json& p) { return Vec3(p[0], p[1], p[2]); };
  for (std::size_t i = 0; i < paths.size(); ++i) {
    EXPECT_EQ(paths[i]["closed"], true);
    // on the surface, and passing every point it joins (resampled at about an edge)
    for (const json& p : paths[i]["points"]) {
      ASSERT_LT((surface.closest(point(p)).position - point(p)).norm(), 1e-6);
    }
    for (const json& given : f.contour["contours"][i]["points"]) {
      double nearest = 1e300;
      for (const json& p : paths[i]["points"]) {
        nearest = std::min(nearest, (point(p) - point(given)).norm());
      }
      EXPECT_LT(nearest, 1.5 * edge);
    }
  }
  auto one_point = served.client().Post(
      "/api/sessions/" + s + "/paths",
      R"({"contours": [{"closed": true, "points": [[50, 35, 0]]}]})", "application/json");
  EXPECT_EQ(one_point->status, 400);
  auto no_mesh = served.client().Post("/api/sessions/" + served.session() + "/paths",
                                      f.contour.dump(), "application/json");
  EXPECT_EQ(no_mesh->status, 409);
}

TEST(Workbench, ExtractsAndServesTheOutputsAndValues) {
  Served served({});
  const std::string s = served.session_with_mesh();
  const SceneFiles& f = scene_files();
  const json job = served.run(s, {{"kind", "extract"},
                                  {"spots", f.spots},
                                  {"contour", f.contour},
                                  {"options", {{"method", "smooth"}}}});
  ASSERT_EQ(job["state"], "done") << job.dump();
  EXPECT_EQ(job["report"]["method"], "smooth");
  // At 6,000 vertices the hole between the bird's legs and the branch is one coarse segment
  // across: its contour collapses, and the report says the hole is part of the region.
  EXPECT_EQ(
      job["report"]["problems"],
      json::array({"contour 1 (in a hole) collapsed: the hole is part of the relief region"}));
  EXPECT_EQ(job["values"], json::array({"labels"}));
  for (const char* file :
       {"relief.ply", "labels.txt", "boundary.json", "report.json", "snake.json"}) {
    EXPECT_NE(std::find(job["files"].begin(), job["files"].end(), file), job["files"].end())
        << file;
  }
  const std::string base = "/api/sessions/" + s + "/jobs/" + job["id"].get<std::string>();
  auto labels = served.client().Get(base + "/values/labels");
  ASSERT_EQ(labels->body.size(), 4 * f.vertices);
  std::vector<float> values(f.vertices);
  std::memcpy(values.data(), labels->body.data(), labels->body.size());
  const auto relief = std::count(values.begin(), values.end(), 1.0f);
  EXPECT_GT(relief, 0);
  EXPECT_LT(relief, long(f.vertices) / 2);
  // scored against the truth as `reliefseg score` does
  auto score = served.client().Post(base + "/score", read_file(f.dir / "truth.txt"), "text/plain");
  ASSERT_EQ(score->status, 200) << score->body;
  const std::vector<int> truth = read_labels(f.dir / "truth.txt");
  const std::vector<int> written =
      parse_labels(served.client().Get(base + "/files/labels.txt")->body, "labels");
  EXPECT_DOUBLE_EQ(json::parse(score->body)["kappa"].get<double>(),
                   score_labels(truth, written).kappa);
  EXPECT_EQ(served.client().Post(base + "/score", "0\n1\n", "text/plain")->status, 400);
  auto report = served.client().Get(base + "/files/report.json");
  EXPECT_EQ(json::parse(report->body)["method"], "smooth");
  EXPECT_EQ(served.client().Get(base + "/files/nothing.ply")->status, 404);
  EXPECT_EQ(served.client().Get(base + "/values/nothing")->status, 404);
}

TEST(Workbench, ASecondClassificationComputesOnlyTheFeaturesTheFirstDidNot) {
  Served served({});
  const std::string s = served.session_with_mesh();
  const SceneFiles& f = scene_files();
  auto cache = [&] {
    return json::parse(served.client().Get("/api/sessions/" + s)->body)["feature_cache"];
  };
  const json first = served.run(s, {{"kind", "classify"}, {"spots", f.spots}});
  ASSERT_EQ(first["state"], "done") << first.dump();
  const json after_first = cache();
  EXPECT_GT(after_first["rows_computed"].get<int>(), 0);
  EXPECT_GT(after_first["columns_computed"].get<int>(), 0);
  // the same spots again: nothing computed, the same result
  const json second = served.run(s, {{"kind", "classify"}, {"spots", f.spots}});
  EXPECT_EQ(cache(), after_first);
  EXPECT_EQ(second["report"]["features"], first["report"]["features"]);
  EXPECT_EQ(second["report"]["kappa"], first["report"]["kappa"]);
  // a spot moved: only its vertices' features are new
  json moved = f.spots;
  moved["background"][0]["center"][0] = moved["background"][0]["center"][0].get<double>() + 3.0;
  ASSERT_EQ(served.run(s, {{"kind", "classify"}, {"spots", moved}})["state"], "done");
  const int new_rows =
      cache()["rows_computed"].get<int>() - after_first["rows_computed"].get<int>();
  EXPECT_GT(new_rows, 0);
  EXPECT_LT(new_rows, after_first["rows_computed"].get<int>() / 4);
}

TEST(Workbench, StreamsAJobsStagesAsServerSentEvents) {
  Served served({});
  const std::string s = served.session_with_mesh();
  auto res =
      served.post("/api/sessions/" + s + "/jobs", {{"kind", "partition"}, {"options", {{"k", 3}}}});
  ASSERT_EQ(res->status, 202);
  const std::string id = json::parse(res->body)["id"];
  std::vector<json> events;
  std::string buffer;
  served.client().Get("/api/sessions/" + s + "/jobs/" + id + "/events",
                      [&](const char* data, std::size_t n) {
                        buffer.append(data, n);
                        for (std::size_t at; (at = buffer.find("\n\n")) != std::string::npos;) {
                          const std::string event = buffer.substr(0, at);
                          buffer.erase(0, at + 2);
                          if (event.starts_with("data: "))
                            events.push_back(json::parse(event.substr(6)));
                        }
                        return true;
                      });
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back()["state"], "done") << events.back().dump();
  EXPECT_EQ(events.back()["report"]["parts"], 3);
  bool saw_stage = false;
  for (const json& e : events) saw_stage |= e["stage"] == "clustering";
  EXPECT_TRUE(saw_stage);
}

TEST(Workbench, KeepsSessionsApart) {
  Served served({});
  const std::string a = served.session_with_mesh(), b = served.session();
  const json job = served.run(a, {{"kind", "partition"}, {"options", {{"k", 2}}}});
  ASSERT_EQ(job["state"], "done");
  const std::string id = job["id"];
  EXPECT_EQ(served.client().Get("/api/sessions/" + b + "/jobs/" + id)->status, 404);
  EXPECT_EQ(
      served.client().Get("/api/sessions/" + b + "/jobs/" + id + "/files/report.json")->status,
      404);
  EXPECT_EQ(served.client().Delete("/api/sessions/" + b + "/jobs/" + id)->status, 404);
  EXPECT_EQ(json::parse(served.client().Get("/api/sessions/" + b)->body)["mesh"], nullptr);
}

TEST(Workbench, RunsJobsOfTwoSessionsAtOnceAndRefusesBeyondTheQueue) {
  WorkbenchOptions options;
  options.workers = 2;
  options.queue_limit = 2;
  Served served(options);
  const std::string a = served.session_with_mesh(), b = served.session_with_mesh();
  std::vector<std::pair<std::string, std::string>> jobs;
  int refused = 0;
  for (int i = 0; i < 8; ++i) {
    const std::string& s = i % 2 ? a : b;
    auto res = served.post("/api/sessions/" + s + "/jobs",
                           {{"kind", "remesh"}, {"options", {{"faces", 2000}, {"levels", 1}}}});
    if (res->status == 503) {
      ++refused;
      EXPECT_NE(error_of(res).find("waiting"), std::string::npos);
      continue;
    }
    ASSERT_EQ(res->status, 202) << res->body;
    jobs.emplace_back(s, json::parse(res->body)["id"]);
  }
  EXPECT_GT(refused, 0);
  EXPECT_GE(jobs.size(), 2u);
  for (const auto& [s, id] : jobs) {
    const json j = served.wait(s, id);
    EXPECT_EQ(j["state"], "done") << j.dump();
    EXPECT_NE(std::find(j["files"].begin(), j["files"].end(), "level1.ply"), j["files"].end());
  }
}

TEST(Workbench, CancelsAQueuedAndARunningJob) {
  WorkbenchOptions options;
  options.workers = 1;
  Served served(options);
  const std::string s = served.session();
  ASSERT_EQ(served.post("/api/sessions/" + s + "/open", {{"name", "large.ply"}})->status, 200);
  const json remesh = {{"kind", "remesh"}, {"options", {{"faces", 2000}, {"levels", 2}}}};
  auto first = served.post("/api/sessions/" + s + "/jobs", remesh);
  auto second = served.post("/api/sessions/" + s + "/jobs", remesh);
  const std::string running = json::parse(first->body)["id"];
  const std::string queued = json::parse(second->body)["id"];
  auto cancelled = served.client().Delete("/api/sessions/" + s + "/jobs/" + queued);
  EXPECT_EQ(json::parse(cancelled->body)["state"], "cancelled");
  // once the first has started its rounds (about 0.1 s each), cancel it: it stops at the next
  for (int i = 0; i < 1000; ++i) {
    const json j =
        json::parse(served.client().Get("/api/sessions/" + s + "/jobs/" + running)->body);
    if (j["stages"] >= 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  served.client().Delete("/api/sessions/" + s + "/jobs/" + running);
  const json j = served.wait(s, running);
  EXPECT_EQ(j["state"], "cancelled") << j.dump();
  EXPECT_LT(j["stages"].get<int>(), 8);
  EXPECT_EQ(served.wait(s, queued)["state"], "cancelled");
  // the session goes on
  EXPECT_EQ(served.run(s, {{"kind", "partition"}, {"options", {{"k", 2}}}})["state"], "done");
}

TEST(Workbench, AServerWithATokenRefusesRequestsWithoutIt) {
  WorkbenchOptions options;
  options.token = random_token();
  Served served(options);
  EXPECT_EQ(served.client().Get("/api/meshes")->status, 401);
  EXPECT_EQ(served.client().Get("/api/meshes?token=wrong")->status, 401);
  EXPECT_EQ(served.client().Get("/api/meshes?token=" + options.token)->status, 200);
  httplib::Headers bearer = {{"Authorization", "Bearer " + options.token}};
  EXPECT_EQ(served.client().Get("/api/meshes", bearer)->status, 200);
  EXPECT_EQ(served.client().Get("/", bearer)->status, 200);
  // the page's URL sets a cookie with the token, which its own requests then carry
  auto page = served.client().Get("/?token=" + options.token);
  ASSERT_EQ(page->status, 200);
  const std::string cookie = page->get_header_value("Set-Cookie");
  EXPECT_EQ(cookie.rfind("reliefseg_token=" + options.token + ";", 0), 0u) << cookie;
  EXPECT_NE(cookie.find("HttpOnly"), std::string::npos);
  httplib::Headers with_cookie = {{"Cookie", "theme=dark; reliefseg_token=" + options.token}};
  EXPECT_EQ(served.client().Get("/app.js", with_cookie)->status, 200);
  EXPECT_EQ(served.client().Get("/app.js")->status, 401);
  httplib::Headers wrong_cookie = {{"Cookie", "reliefseg_token=" + options.token + "x"}};
  EXPECT_EQ(served.client().Get("/app.js", wrong_cookie)->status, 401);
}

TEST(Workbench, RefusesAPortInUse) {
  WorkbenchOptions first;
  first.port = 0;
  first.data_dir = scene_files().dir / "data";
  const Workbench serving(first);
  WorkbenchOptions second = first;
  second.port = serving.port();
  EXPECT_THROW(Workbench{second}, IoError);
}

TEST(Workbench, RefusesAnOpenHostWithoutATokenAndAMissingDataFolder) {
  WorkbenchOptions open;
  open.host = "0.0.0.0";
  EXPECT_THROW(Workbench{open}, InvalidInput);
  WorkbenchOptions missing;
  missing.data_dir = "/nonexistent/folder";
  EXPECT_THROW(Workbench{missing}, InvalidInput);
}

}  // namespace
}  // namespace reliefseg::cli
