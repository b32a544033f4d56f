#pragma once

// The interactive workbench of `reliefseg serve` (docs/workbench.md): an HTTP server of the
// page built from web/ and of the JSON API the page and scripts use.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace reliefseg::cli {

struct WorkbenchOptions {
  std::string host = "127.0.0.1";  ///< the address to bind
  int port = 8080;                 ///< 0: any free port (port() says which)
  /// When not empty, every request must carry it (`Authorization: Bearer TOKEN` or
  /// `?token=TOKEN`); required for a host other than loopback.
  std::string token;
  std::vector<std::filesystem::path> meshes;        ///< offered by file name
  std::filesystem::path data_dir;                   ///< its mesh files offered by relative path
  std::size_t upload_limit = std::size_t(1) << 30;  ///< bytes of a request's body
  int workers = 1;                                  ///< jobs that run at once
  std::size_t queue_limit = 8;                      ///< jobs that wait; a further one is refused
  std::size_t max_sessions = 64;   ///< beyond it the least recently used session is dropped
  std::filesystem::path work_dir;  ///< the jobs' output folders; created, removed at the end
};

/// 128 random bits as 32 hex digits (from std::random_device): session and job ids, tokens.
std::string random_token();

/// Sessions (one a browser tab) each hold a mesh; jobs (classify, extract, partition,
/// remesh) run the CLI's commands (commands.h) on it on a worker pool, report their stages as
/// server-sent events, can be cancelled at the next stage and leave their output files for
/// download. No path in a request reaches the file system: meshes are opened by the names the
/// server lists, files by the names a job wrote.
class Workbench {
 public:
  /// Lists the meshes and binds the address.
  /// \throw InvalidInput if a mesh or the data folder does not exist, or a non-loopback host
  ///        has no token; IoError if the address cannot be bound or the work folder made.
  explicit Workbench(WorkbenchOptions options);
  ~Workbench();
  Workbench(const Workbench&) = delete;
  Workbench& operator=(const Workbench&) = delete;

  int port() const;
  /// Answers requests until stop(); the running job is cancelled, the work folder removed.
  void serve();
  /// Makes serve() return; callable from any thread.
  void stop();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace reliefseg::cli
