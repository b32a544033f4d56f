#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "cli.h"
#include "workbench.h"

namespace reliefseg::cli {

namespace {

std::atomic<bool> g_interrupted = false;

extern "C" void on_interrupt(int) {
  g_interrupted = true;
}

struct ServeCommand {
  WorkbenchOptions options;
  bool token = false;
  std::size_t upload_limit_mib = 1024;
};

void run(ServeCommand& c) {
  if (c.token) c.options.token = random_token();
  c.options.upload_limit = c.upload_limit_mib << 20;
  Workbench workbench(c.options);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  std::jthread watcher([&workbench](std::stop_token stop) {
    while (!stop.stop_requested() && !g_interrupted) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    workbench.stop();
  });
  const std::string host =
      c.options.host.find(':') != std::string::npos ? "[" + c.options.host + "]" : c.options.host;
  std::printf("reliefseg workbench: http://%s:%d/%s\n", host.c_str(), workbench.port(),
              c.options.token.empty() ? "" : ("?token=" + c.options.token).c_str());
  std::fflush(stdout);
  spdlog::info("serving until interrupted (Ctrl-C)");
  workbench.serve();
  watcher.request_stop();
}

}  // namespace

void register_serve(CLI::App& app, const GlobalOptions&) {
  auto c = std::make_shared<ServeCommand>();
  CLI::App* command = app.add_subcommand(
      "serve",
      "The workbench in a browser (docs/workbench.md): open a mesh, paint training spots, draw "
      "contours, run classify, extract, partition and remesh and look at their results; prints "
      "the URL to open");
  command->add_option("MESH", c->options.meshes, "meshes to offer (by file name)");
  command->add_option("--data-dir", c->options.data_dir,
                      "a folder whose mesh files (.off, .obj, .ply, .stl) are offered");
  command->add_option("--host", c->options.host, "the address to listen on")->capture_default_str();
  command->add_option("--port", c->options.port, "the port to listen on; 0 = any free one")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  command->add_flag("--token", c->token,
                    "require a random token, printed once in the URL, on every request "
                    "(needed for a --host other than loopback)");
  command->add_option("--upload-limit", c->upload_limit_mib, "largest upload, MiB")
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 20))
      ->capture_default_str();
  command->add_option("--workers", c->options.workers, "jobs that run at once")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command->add_option("--queue", c->options.queue_limit, "jobs that may wait for a worker")
      ->check(CLI::Range(std::size_t(1), std::size_t(1000)))
      ->capture_default_str();
  command->callback([c] { run(*c); });
}

}  // namespace reliefseg::cli
