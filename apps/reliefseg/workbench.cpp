#include "workbench.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "cli.h"
#include "commands.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/io.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/eval/label_scores.h"
#include "reliefseg/snake/snake_curve.h"
#include "reports.h"
#include "web_assets.h"

// Last: it includes <resolv.h>, whose macro _res breaks Eigen's headers.
#include <httplib.h>

namespace reliefseg::cli {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// A request the API refuses: its HTTP status and the one line that says why.
class HttpError : public std::runtime_error {
 public:
  HttpError(int status, const std::string& message) : std::runtime_error(message), status(status) {}
  int status;
};

/// Thrown from a job's stage callback once it is cancelled; not a std::exception, so that no
/// handler of the library's errors mistakes it for one.
struct JobCancelled {};

enum class JobState { Queued, Running, Done, NoResult, Failed, Cancelled };

NLOHMANN_JSON_SERIALIZE_ENUM(JobState, {{JobState::Queued, "queued"},
                                        {JobState::Running, "running"},
                                        {JobState::Done, "done"},
                                        {JobState::NoResult, "no_result"},
                                        {JobState::Failed, "failed"},
                                        {JobState::Cancelled, "cancelled"}})

struct Job {
  std::string id, kind;
  fs::path dir;
  json options;                    ///< as given, for the page
  std::size_t input_vertices = 0;  ///< of the mesh file the job ran on
  std::function<CommandResult(const StageCallback&)> work;
  std::atomic<bool> cancel{false};

  mutable std::mutex mutex;
  std::condition_variable changed;
  std::uint64_t version = 0;  ///< counts changes, for the event stream
  JobState state = JobState::Queued;
  std::string stage, error;
  int stages = 0;
  double seconds = 0;
  json report;
  std::map<std::string, std::vector<float>> values;

  bool finished() const { return state != JobState::Queued && state != JobState::Running; }

  template <typename F>
  void update(F&& change) {
    {
      std::lock_guard lock(mutex);
      change();
      ++version;
    }
    changed.notify_all();
  }

  /// The job as the API shows it; the report and the value names once finished.
  json describe() const {
    std::lock_guard lock(mutex);
    json j = {{"id", id},       {"kind", kind},     {"state", state},
              {"stage", stage}, {"stages", stages}, {"options", options}};
    if (!error.empty()) j["error"] = error;
    if (finished()) {
      j["seconds"] = seconds;
      j["report"] = report;
      json names = json::array();
      for (const auto& [name, v] : values) names.push_back(name);
      j["values"] = names;
      json files = json::array();
      std::error_code ec;
      for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        // a name starting with a dot is a write in progress (write_file_atomically)
        if (entry.is_regular_file() && !name.starts_with(".")) files.push_back(name);
      }
      std::sort(files.begin(), files.end());
      j["files"] = files;
    }
    return j;
  }
};

struct Session {
  std::string id;
  fs::path dir;
  std::mutex mutex;
  std::shared_ptr<const BuiltMesh> mesh;
  std::shared_ptr<const ClosestPointQuery> surface;  ///< of `mesh`, made on first need
  std::shared_ptr<TextureFeatureCache> features;     ///< of `mesh`, for its classifications
  std::string mesh_name;
  json info;
  std::map<std::string, std::shared_ptr<Job>> jobs;
  std::uint64_t last_used = 0;

  /// The open mesh and its closest-point tree (made on first need).
  /// \throw HttpError 409 when no mesh is open.
  std::pair<std::shared_ptr<const BuiltMesh>, std::shared_ptr<const ClosestPointQuery>>
  surface_of() {
    std::lock_guard lock(mutex);
    if (!mesh) throw HttpError(409, "open a mesh first");
    if (!surface) surface = std::make_shared<const ClosestPointQuery>(mesh->mesh);
    return {mesh, surface};
  }
};

const char* content_type_of(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".json") return "application/json";
  if (ext == ".txt" || ext == ".seg") return "text/plain";
  return "application/octet-stream";
}

void send_json(httplib::Response& res, const json& j, int status = 200) {
  res.status = status;
  res.set_content(j.dump(), "application/json");
}

/// A request body as JSON. \throw HttpError 400.
json body_json(const httplib::Request& req) {
  try {
    return req.body.empty() ? json::object() : json::parse(req.body);
  } catch (const json::exception& e) {
    throw HttpError(400, fmt::format("the request body is not JSON: {}", e.what()));
  }
}

/// The mesh as the page draws it: "RSMESH01", uint32 #V, uint32 #F, #V x 3 float32
/// positions, #F x 3 uint32 corners, little-endian.
std::string mesh_bytes(const SurfaceMesh& mesh) {
  const std::uint32_t nv = std::uint32_t(mesh.n_vertices()), nf = std::uint32_t(mesh.n_faces());
  std::string out(16 + 12 * std::size_t(nv) + 12 * std::size_t(nf), '\0');
  char* p = out.data();
  std::memcpy(p, "RSMESH01", 8);
  std::memcpy(p + 8, &nv, 4);
  std::memcpy(p + 12, &nf, 4);
  auto* xyz = reinterpret_cast<float*>(p + 16);
  for (Vertex v : mesh.vertices()) {
    for (int i = 0; i < 3; ++i) *xyz++ = float(mesh.position(v)[i]);
  }
  auto* corners = reinterpret_cast<std::uint32_t*>(p + 16 + 12 * std::size_t(nv));
  for (Face f : mesh.faces()) {
    for (Vertex v : mesh.face_vertices(f)) *corners++ = v.idx();
  }
  return out;
}

/// One of the names of an enum's table (enum_names.h). \throw HttpError 400.
template <typename Enum>
Enum enum_option(const json& options, const char* key, Enum fallback) {
  if (!options.contains(key)) return fallback;
  const std::optional<Enum> value =
      options[key].is_string() ? from_name<Enum>(options[key].get<std::string>()) : std::nullopt;
  if (!value) {
    throw HttpError(400,
                    fmt::format("option {} is not one of {{{}}}", key, names_joined<Enum>(",")));
  }
  return *value;
}

/// A number option within [low, high]. \throw HttpError 400.
template <typename T>
T number_option(const json& options, const char* key, T fallback, double low, double high) {
  if (!options.contains(key)) return fallback;
  const json& v = options[key];
  if (!v.is_number() || !(v.get<double>() >= low && v.get<double>() <= high) ||
      (std::is_integral_v<T> && !v.is_number_integer())) {
    throw HttpError(400, fmt::format("option {} must be a{} number in [{}, {}]", key,
                                     std::is_integral_v<T> ? "n integer" : "", low, high));
  }
  return v.get<T>();
}

/// Refuses options a kind of job does not take. \throw HttpError 400.
void check_option_names(const json& options, const std::set<std::string>& known,
                        const std::string& kind) {
  if (!options.is_object()) throw HttpError(400, "options must be a JSON object");
  for (const auto& [key, value] : options.items()) {
    if (!known.contains(key)) throw HttpError(400, fmt::format("{} takes no option {}", kind, key));
  }
}

}  // namespace

std::string random_token() {
  static std::mutex mutex;
  static std::random_device device;
  std::lock_guard lock(mutex);
  std::string id;
  for (int i = 0; i < 4; ++i) id += fmt::format("{:08x}", device());
  return id;
}

struct Workbench::State {
  WorkbenchOptions options;
  httplib::Server server;
  int port = 0;
  fs::path work;
  std::map<std::string, fs::path> meshes;  ///< the names offered, to their files

  std::mutex sessions_mutex;
  std::map<std::string, std::shared_ptr<Session>> sessions;
  std::uint64_t clock = 0;

  std::mutex queue_mutex;
  std::condition_variable queue_changed;
  std::deque<std::shared_ptr<Job>> queue;
  std::set<std::shared_ptr<Job>> running;
  std::atomic<bool> stopping = false;
  std::vector<std::thread> workers;

  explicit State(WorkbenchOptions o) : options(std::move(o)) {}

  void list_meshes();
  void routes();
  void work_loop();
  void run_job(Job& job);

  std::shared_ptr<Session> session(const std::string& id);
  std::shared_ptr<Job> job(Session& s, const std::string& id);
  json open_mesh(Session& s, std::shared_ptr<const BuiltMesh> mesh, const std::string& name);
  std::shared_ptr<Job> make_job(Session& s, const json& request);
  void enqueue(Session& s, const std::shared_ptr<Job>& job);
};

void Workbench::State::list_meshes() {
  auto offer = [this](const std::string& name, const fs::path& path) {
    std::string unique = name;
    for (int i = 2; meshes.contains(unique); ++i) unique = fmt::format("{} ({})", name, i);
    meshes[unique] = path;
  };
  for (const fs::path& path : options.meshes) {
    if (!fs::is_regular_file(path))
      throw InvalidInput(fmt::format("{}: no such file", path.string()));
    offer(path.filename().string(), path);
  }
  if (options.data_dir.empty()) return;
  if (!fs::is_directory(options.data_dir)) {
    throw InvalidInput(fmt::format("{}: no such folder", options.data_dir.string()));
  }
  for (const auto& entry : fs::recursive_directory_iterator(
           options.data_dir, fs::directory_options::skip_permission_denied)) {
    if (!entry.is_regular_file()) continue;
    try {
      format_from_path(entry.path());
    } catch (const InvalidInput&) {
      continue;  // not a mesh file
    }
    offer(fs::relative(entry.path(), options.data_dir).generic_string(), entry.path());
  }
}

std::shared_ptr<Session> Workbench::State::session(const std::string& id) {
  std::lock_guard lock(sessions_mutex);
  const auto it = sessions.find(id);
  if (it == sessions.end()) throw HttpError(404, "no such session (it may have been dropped)");
  it->second->last_used = ++clock;
  return it->second;
}

std::shared_ptr<Job> Workbench::State::job(Session& s, const std::string& id) {
  std::lock_guard lock(s.mutex);
  const auto it = s.jobs.find(id);
  if (it == s.jobs.end()) throw HttpError(404, "no such job in this session");
  return it->second;
}

json Workbench::State::open_mesh(Session& s, std::shared_ptr<const BuiltMesh> mesh,
                                 const std::string& name) {
  json info = mesh_json(*mesh);
  info["name"] = name;
  std::lock_guard lock(s.mutex);
  s.features = std::make_shared<TextureFeatureCache>(mesh->mesh);
  s.mesh = std::move(mesh);
  s.surface.reset();
  s.mesh_name = name;
  s.info = info;
  return info;
}

/// A job from a request {"kind", "spots", "contour", "options"}, its input checked against
/// the session's mesh. \throw HttpError 400 or 409, InvalidInput.
std::shared_ptr<Job> Workbench::State::make_job(Session& s, const json& request) {
  std::shared_ptr<const BuiltMesh> mesh;
  std::shared_ptr<TextureFeatureCache> cache;
  {
    std::lock_guard lock(s.mutex);
    mesh = s.mesh;
    cache = s.features;
  }
  if (!mesh) throw HttpError(409, "open a mesh first");
  if (!request.is_object() || !request.contains("kind") || !request["kind"].is_string()) {
    throw HttpError(400, "a job needs a kind: classify, extract, partition or remesh");
  }
  auto job = std::make_shared<Job>();
  job->id = random_token();
  job->kind = request["kind"].get<std::string>();
  job->dir = s.dir / job->id;
  job->input_vertices = mesh->report.input_vertices;
  job->options = request.value("options", json::object());
  const json& o = job->options;
  auto spots = [&](bool required) -> std::optional<TrainingSpots> {
    if (!request.contains("spots") || request["spots"].is_null()) {
      if (required) throw HttpError(400, fmt::format("{} needs spots", job->kind));
      return std::nullopt;
    }
    TrainingSpots t = parse_spots(request["spots"].dump(), "spots");
    resolve_spots(*s.surface_of().second, t);  // spots off the surface are refused now
    return t;
  };
  auto classifier = [&](ClassificationOptions& c) {
    c.feature_cache = cache.get();  // the lambdas below hold `cache`
    c.strategy = enum_option(o, "select", c.strategy);
    c.texture.radius = number_option(o, "radius", c.texture.radius, 1e-12, 1e12);
    c.seed = number_option<std::uint64_t>(o, "seed", c.seed, 0, 1e15);
  };
  const std::string out = job->dir.string();
  if (job->kind == "classify") {
    check_option_names(o, {"select", "radius", "seed", "proxy"}, job->kind);
    ClassifyCommand c{.mesh = s.mesh_name, .spots = "spots", .out = out};
    c.training = *spots(true);
    classifier(c.options);
    c.proxy.enabled = o.value("proxy", true);
    job->work = [mesh, cache, c](const StageCallback& stage) {
      return classify_mesh(std::chrono::steady_clock::now(), *mesh, c, stage);
    };
  } else if (job->kind == "extract") {
    check_option_names(o, {"method", "relief_height", "select", "radius", "seed", "proxy"},
                       job->kind);
    ExtractCommand c{.mesh = s.mesh_name, .spots = "spots", .contour = "contour", .out = out};
    c.options.method = enum_option(o, "method", c.options.method);
    c.training = spots(c.options.method == ExtractionMethod::Classify);
    if (!c.training) c.spots.clear();
    if (!request.contains("contour")) throw HttpError(400, "extract needs a contour");
    c.contours = parse_curves(request["contour"].dump(), "contour");
    check_curves(*s.surface_of().second, c.contours);
    c.options.boundary.relief_height =
        number_option(o, "relief_height", c.options.boundary.relief_height, 1e-12, 1e12);
    classifier(c.options.classification);
    c.proxy.enabled = o.value("proxy", true);
    job->work = [mesh, cache, c](const StageCallback& stage) {
      return extract_mesh(std::chrono::steady_clock::now(), *mesh, c, stage);
    };
  } else if (job->kind == "partition") {
    check_option_names(o, {"k", "levels", "faces"}, job->kind);
    PartitionCommand c{.mesh = s.mesh_name, .out = out};
    c.k = number_option<std::size_t>(o, "k", 0, 1, 1000);
    c.options.levels = number_option(o, "levels", c.options.levels, 1, 4);
    c.options.coarse_faces =
        number_option(o, "faces", c.options.coarse_faces, double(kMinTargetFaces), 1e7);
    resolve_partition_options(c);
    job->work = [mesh, c](const StageCallback& stage) {
      return partition_mesh(std::chrono::steady_clock::now(), *mesh, c, stage);
    };
  } else if (job->kind == "remesh") {
    check_option_names(o, {"faces", "levels"}, job->kind);
    RemeshCommand c{.mesh = s.mesh_name, .out = out};
    if (!o.contains("faces")) throw HttpError(400, "remesh needs options.faces");
    c.remeshing.target_faces =
        number_option<std::size_t>(o, "faces", 0, double(kMinTargetFaces), 5e7);
    c.hierarchy.levels = number_option(o, "levels", 0, 0, 5);
    check_hierarchy_faces(mesh->mesh.n_faces(), c.remeshing.target_faces, c.hierarchy.levels);
    job->work = [mesh, c](const StageCallback& stage) {
      return remesh_mesh(std::chrono::steady_clock::now(), *mesh, c, stage);
    };
  } else {
    throw HttpError(
        400, fmt::format("no job kind {}: classify, extract, partition or remesh", job->kind));
  }
  return job;
}

void Workbench::State::enqueue(Session& s, const std::shared_ptr<Job>& job) {
  {
    std::lock_guard lock(queue_mutex);
    if (queue.size() >= options.queue_limit) {
      throw HttpError(503,
                      fmt::format("{} jobs are waiting already; try again later", queue.size()));
    }
    queue.push_back(job);
  }
  {
    std::lock_guard lock(s.mutex);
    s.jobs[job->id] = job;
  }
  queue_changed.notify_one();
}

void Workbench::State::work_loop() {
  for (;;) {
    std::shared_ptr<Job> job;
    {
      std::unique_lock lock(queue_mutex);
      queue_changed.wait(lock, [this] { return stopping || !queue.empty(); });
      if (stopping) return;
      job = queue.front();
      queue.pop_front();
      running.insert(job);
    }
    run_job(*job);
    std::lock_guard lock(queue_mutex);
    running.erase(job);
  }
}

void Workbench::State::run_job(Job& job) {
  const auto start = std::chrono::steady_clock::now();
  auto finish = [&](JobState state, std::string error = {}) {
    job.update([&] {
      job.state = state;
      job.error = std::move(error);
      job.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
  };
  if (job.cancel) return finish(JobState::Cancelled);
  job.update([&] { job.state = JobState::Running; });
  const StageCallback stage = [&job](const std::string& name) {
    if (job.cancel) throw JobCancelled{};
    job.update([&] {
      job.stage = name;
      ++job.stages;
    });
  };
  try {
    create_output_folder(job.dir);
    CommandResult result = job.work(stage);
    job.update([&] {
      job.report = std::move(result.report);
      job.values = std::move(result.values);
    });
    finish(JobState::Done);
  } catch (const JobCancelled&) {
    finish(JobState::Cancelled);
  } catch (const NoResult& e) {
    try {
      job.update([&] { job.report = json::parse(read_file(job.dir / "report.json")); });
    } catch (const std::exception&) {
    }
    finish(JobState::NoResult, e.what());
  } catch (const std::bad_alloc&) {
    finish(JobState::Failed, "out of memory");
  } catch (const std::exception& e) {
    finish(JobState::Failed, e.what());
  }
}

void Workbench::State::routes() {
  using httplib::Request, httplib::Response;
  // The token: as a bearer header (scripts), in the query (the printed URL, links), or in the
  // cookie set by a request that gave it in the query (the page's own files and requests).
  server.set_pre_routing_handler([this](const Request& req, Response& res) {
    if (options.token.empty()) return httplib::Server::HandlerResponse::Unhandled;
    const std::string cookie = "reliefseg_token=" + options.token;
    const std::string cookies = req.get_header_value("Cookie");
    const bool in_query = req.get_param_value("token") == options.token;
    const bool ok = in_query ||
                    req.get_header_value("Authorization") == "Bearer " + options.token ||
                    ("; " + cookies + ";").find("; " + cookie + ";") != std::string::npos;
    if (in_query) res.set_header("Set-Cookie", cookie + "; Path=/; HttpOnly; SameSite=Strict");
    if (ok) return httplib::Server::HandlerResponse::Unhandled;
    send_json(res, {{"error", "this server needs its token (?token= or Authorization: Bearer)"}},
              401);
    return httplib::Server::HandlerResponse::Handled;
  });
  server.set_exception_handler([](const Request&, Response& res, std::exception_ptr error) {
    try {
      std::rethrow_exception(error);
    } catch (const HttpError& e) {
      send_json(res, {{"error", e.what()}}, e.status);
    } catch (const InvalidInput& e) {
      send_json(res, {{"error", e.what()}}, 400);
    } catch (const std::bad_alloc&) {
      send_json(res, {{"error", "out of memory"}}, 500);
    } catch (const std::exception& e) {
      send_json(res, {{"error", e.what()}}, 500);
    } catch (...) {
      send_json(res, {{"error", "unknown error"}}, 500);
    }
  });
  server.set_error_handler([](const Request&, Response& res) {
    if (!res.body.empty()) return;
    const std::string why = res.status == 413 ? "the request is larger than the upload limit"
                            : res.status == 404
                                ? "no such resource"
                                : fmt::format("the request failed (HTTP {})", res.status);
    send_json(res, {{"error", why}}, res.status);
  });

  for (const WebAsset& asset : web_assets()) {
    server.Get(asset.path, [&asset](const Request&, Response& res) {
      res.set_content(reinterpret_cast<const char*>(asset.data), asset.size, asset.content_type);
    });
  }

  server.Get("/api/meshes", [this](const Request&, Response& res) {
    json names = json::array();
    for (const auto& [name, path] : meshes) names.push_back(name);
    send_json(res, {{"meshes", names}, {"upload_limit", options.upload_limit}});
  });

  server.Post("/api/sessions", [this](const Request&, Response& res) {
    auto s = std::make_shared<Session>();
    s->id = random_token();
    s->dir = work / s->id;
    std::lock_guard lock(sessions_mutex);
    if (sessions.size() >= options.max_sessions) {
      auto oldest = std::min_element(sessions.begin(), sessions.end(), [](auto& a, auto& b) {
        return a.second->last_used < b.second->last_used;
      });
      sessions.erase(oldest);  // its files stay until the server stops: a job may be writing
    }
    s->last_used = ++clock;
    sessions[s->id] = s;
    send_json(res, {{"session", s->id}}, 201);
  });

  const std::string session = R"(/api/sessions/([0-9a-f]{32}))";
  const std::string job = session + R"(/jobs/([0-9a-f]{32}))";

  server.Get(session, [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    std::lock_guard lock(s->mutex);
    json jobs = json::array();
    for (const auto& [id, j] : s->jobs) jobs.push_back(id);
    json cache;
    if (s->features) {
      const TextureFeatureCacheStats stats = s->features->stats();
      cache = {{"rows_computed", stats.rows_computed},
               {"columns_computed", stats.columns_computed}};
    }
    send_json(
        res,
        {{"mesh", s->mesh ? json(s->info) : json()}, {"jobs", jobs}, {"feature_cache", cache}});
  });

  server.Post(session + "/open", [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    const json body = body_json(req);
    const std::string name = body.value("name", "");
    const auto it = meshes.find(name);
    if (it == meshes.end()) throw HttpError(404, fmt::format("no mesh named '{}' here", name));
    auto mesh = std::make_shared<const BuiltMesh>(read_mesh(it->second));
    send_json(res, open_mesh(*s, std::move(mesh), name));
  });

  server.Post(session + "/upload", [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    const std::string name = fs::path(req.get_param_value("name")).filename().string();
    if (name.empty()) throw HttpError(400, "an upload needs ?name=FILE.off|obj|ply|stl");
    auto mesh = std::make_shared<const BuiltMesh>(
        read_mesh_from_memory(req.body, format_from_path(name), name));
    send_json(res, open_mesh(*s, std::move(mesh), name));
  });

  server.Get(session + "/mesh", [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    std::shared_ptr<const BuiltMesh> mesh;
    {
      std::lock_guard lock(s->mutex);
      mesh = s->mesh;
    }
    if (!mesh) throw HttpError(409, "open a mesh first");
    res.set_content(mesh_bytes(mesh->mesh), "application/octet-stream");
  });

  // The contours as extract joins their points: shortest paths along the surface's edges.
  server.Post(session + "/paths", [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    const auto [mesh, surface] = s->surface_of();
    const double edge = mean_edge_length(mesh->mesh);
    std::vector<Curve> paths;
    for (const Curve& curve : parse_curves(req.body, "contour")) {
      paths.push_back(to_curve(initial_snake(mesh->mesh, *surface, curve, edge)));
    }
    res.set_content(format_curves(paths), "application/json");
  });

  server.Post(session + "/jobs", [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    const std::shared_ptr<Job> j = make_job(*s, body_json(req));
    enqueue(*s, j);
    send_json(res, j->describe(), 202);
  });

  server.Get(job, [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    send_json(res, this->job(*s, req.matches[2])->describe());
  });

  server.Delete(job, [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    const std::shared_ptr<Job> j = this->job(*s, req.matches[2]);
    j->cancel = true;
    {
      std::lock_guard lock(queue_mutex);
      const auto it = std::find(queue.begin(), queue.end(), j);
      if (it != queue.end()) {
        queue.erase(it);
        j->update([&] { j->state = JobState::Cancelled; });
      }
    }
    send_json(res, j->describe());
  });

  server.Get(job + "/events", [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    const std::shared_ptr<Job> j = this->job(*s, req.matches[2]);
    auto seen = std::make_shared<std::uint64_t>(std::numeric_limits<std::uint64_t>::max());
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream", [this, j, seen](std::size_t, httplib::DataSink& sink) {
          {
            std::unique_lock lock(j->mutex);
            j->changed.wait_for(lock, std::chrono::seconds(1),
                                [&] { return j->version != *seen || stopping; });
            if (stopping) {
              sink.done();
              return true;
            }
            if (j->version == *seen) return sink.write(":\n\n", 3);  // keeps the stream open
            *seen = j->version;
          }
          const json event = j->describe();
          const std::string line = "data: " + event.dump() + "\n\n";
          if (!sink.write(line.data(), line.size())) return false;
          if (event["state"] != "queued" && event["state"] != "running") sink.done();
          return true;
        });
  });

  server.Get(job + R"(/values/([a-z_]+))", [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    const std::shared_ptr<Job> j = this->job(*s, req.matches[2]);
    std::lock_guard lock(j->mutex);
    const auto it = j->values.find(req.matches[3]);
    if (it == j->values.end()) throw HttpError(404, "the job has no such values (yet)");
    res.set_content(reinterpret_cast<const char*>(it->second.data()),
                    it->second.size() * sizeof(float), "application/octet-stream");
  });

  // A job's 0/1 values (`labels`, or ?values=NAME) scored against a truth in labels.txt's
  // layout, one per vertex of the mesh file: what `reliefseg score` prints.
  server.Post(job + "/score", [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    const std::shared_ptr<Job> j = this->job(*s, req.matches[2]);
    const std::vector<int> truth = parse_labels(req.body, "truth");
    const std::string name = req.has_param("values") ? req.get_param_value("values") : "labels";
    std::vector<int> predicted;
    {
      std::lock_guard lock(j->mutex);
      const auto it = j->values.find(name);
      if (it == j->values.end()) throw HttpError(404, "the job has no such values (yet)");
      if (truth.size() != j->input_vertices || it->second.size() < truth.size()) {
        throw HttpError(400, fmt::format("the truth has {} labels, the mesh {} vertices",
                                         truth.size(), j->input_vertices));
      }
      predicted.assign(it->second.begin(), it->second.begin() + long(truth.size()));
    }
    send_json(res, label_scores_json(score_labels(truth, predicted)));
  });

  server.Get(job + R"(/files/([A-Za-z0-9_.]+))", [this](const Request& req, Response& res) {
    auto s = this->session(req.matches[1]);
    const std::shared_ptr<Job> j = this->job(*s, req.matches[2]);
    const json files = j->describe().value("files", json::array());
    const std::string name = req.matches[3];
    if (std::find(files.begin(), files.end(), name) == files.end()) {
      throw HttpError(404, fmt::format("the job wrote no file {}", name));
    }
    res.set_header("Content-Disposition", fmt::format("attachment; filename=\"{}\"", name));
    res.set_content(read_file(j->dir / name), content_type_of(name));
  });
}

Workbench::Workbench(WorkbenchOptions options)
    : state_(std::make_unique<State>(std::move(options))) {
  State& s = *state_;
  const bool loopback =
      s.options.host == "127.0.0.1" || s.options.host == "localhost" || s.options.host == "::1";
  if (!loopback && s.options.token.empty()) {
    throw InvalidInput(fmt::format("serving on {} needs --token", s.options.host));
  }
  s.list_meshes();
  s.work = s.options.work_dir.empty()
               ? fs::temp_directory_path() / ("reliefseg-serve-" + random_token().substr(0, 12))
               : s.options.work_dir;
  create_output_folder(s.work);
  s.server.set_payload_max_length(s.options.upload_limit);
  // SO_REUSEADDR only: cpp-httplib's default SO_REUSEPORT lets a second server bind a port in
  // use, and the kernel then splits the requests (and the sessions) between the two.
  s.server.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  s.routes();
  s.port = s.options.port == 0
               ? s.server.bind_to_any_port(s.options.host)
               : (s.server.bind_to_port(s.options.host, s.options.port) ? s.options.port : -1);
  if (s.port < 0) {
    throw IoError(fmt::format("cannot listen on {}:{}", s.options.host, s.options.port));
  }
  for (int i = 0; i < std::max(1, s.options.workers); ++i) {
    s.workers.emplace_back([&s] { s.work_loop(); });
  }
}

Workbench::~Workbench() {
  State& s = *state_;
  stop();
  for (std::thread& t : s.workers) t.join();
  std::error_code ec;
  fs::remove_all(s.work, ec);
}

int Workbench::port() const {
  return state_->port;
}

void Workbench::serve() {
  state_->server.listen_after_bind();
}

void Workbench::stop() {
  State& s = *state_;
  {
    std::lock_guard lock(s.queue_mutex);
    s.stopping = true;
    for (const auto& job : s.running) job->cancel = true;
    for (const auto& job : s.queue) {
      job->cancel = true;
      job->update([&] { job->state = JobState::Cancelled; });
    }
    s.queue.clear();
  }
  s.queue_changed.notify_all();
  s.server.stop();
}

}  // namespace reliefseg::cli
