#include <spdlog/spdlog.h>

#include <cstdio>
#include <new>

#include "cli.h"
#include "reliefseg/core/errors.h"

int main(int argc, char** argv) {
  using namespace reliefseg;
  CLI::App app{"reliefseg: segment reliefs and parts of scanned triangle meshes", "reliefseg"};
  app.require_subcommand(1, 1);
  app.fallthrough();
  app.set_version_flag("--version", "reliefseg 0.1.0");
  cli::GlobalOptions global;
  app.add_flag("-q,--quiet", global.quiet, "print only errors (and the requested output)");
  cli::register_info(app, global);
  cli::register_convert(app, global);
  cli::register_synth(app, global);
  cli::register_features(app, global);
  cli::register_classify(app, global);
  cli::register_kappa_table(app, global);
  cli::register_extract(app, global);
  cli::register_remesh(app, global);
  cli::register_partition(app, global);
  cli::register_relief_base(app, global);
  cli::register_transfer(app, global);
  cli::register_score(app, global);
  cli::register_score_parts(app, global);
  cli::register_serve(app, global);
  app.parse_complete_callback([&] { cli::setup_logging(global); });

  auto error = [](const char* message) { std::fprintf(stderr, "reliefseg: error: %s\n", message); };
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    error(fmt::format("{} (see --help)", e.what()).c_str());
    return cli::kUsage;
  } catch (const cli::NoResult& e) {
    error(e.what());
    return cli::kNoResult;
  } catch (const InvalidInput& e) {
    error(cli::with_option_names(e.what()).c_str());
    return cli::kBadInput;
  } catch (const std::bad_alloc&) {
    error("out of memory");
    return cli::kFailure;
  } catch (const std::exception& e) {
    error(e.what());
    return cli::kFailure;
  }
  return cli::kSuccess;
}
