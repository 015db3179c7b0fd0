// The `sosvr` command-line tool: parses options and hands the work to the libraries.
// Exit codes: 0 success, 1 a failure (one line on stderr saying what and where), 2 bad usage.
#include <cstdio>
#include <exception>
#include <vector>
#include <string>

#include "command.hpp"
#include "sosvr/core/data/interruption.hpp"

int main(int argc, char** argv) {
  CLI::App app{"sosvr: six-degrees-of-freedom rendering from Stacked OmniStereo captures (GLES 3.0)", "sosvr"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sosvr 0.1.0");

  const std::vector<sosvr::app::Command> commands = {
      sosvr::app::addAnalyzeCommand(app),
      sosvr::app::addBenchCommand(app),
      sosvr::app::addCompareCommand(app),
      sosvr::app::addEncodeCommand(app),
      sosvr::app::addEvalCommand(app),
      sosvr::app::addHmdCommand(app),
      sosvr::app::addImportBlenderCommand(app),
      sosvr::app::addMakeSceneCommand(app),
      sosvr::app::addPlayCommand(app),
      sosvr::app::addProbeCommand(app),
      sosvr::app::addRenderCommand(app),
      sosvr::app::addSelfTestCommand(app),
      sosvr::app::addSoakCommand(app),
      sosvr::app::addStudyCommand(app),
      sosvr::app::addViewCommand(app),
      sosvr::app::addXrCommand(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "sosvr: %s (see sosvr --help)\n", e.what());
    return 2;
  }

  sosvr::installInterruptHandlers();
  for (const auto& command : commands) {
    if (!command.options->parsed()) continue;
    try {
      return command.run();
    } catch (const sosvr::Interrupted& e) {
      std::fprintf(stderr, "sosvr %s: %s\n", command.options->get_name().c_str(), e.what());
      return e.exitCode();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sosvr %s: %s\n", command.options->get_name().c_str(), e.what());
      return 1;
    }
  }
  return 2;
}
