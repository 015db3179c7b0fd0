#pragma once
// How a subcommand plugs into the `sosvr` tool: it registers its options on a CLI11 subcommand and leaves the work to
// `run`, which returns the exit code (0 success, 1 failure). Usage errors (exit 2) are CLI11's job.
#include <functional>

#include <CLI/CLI.hpp>

namespace sosvr::app {

using CommandRun = std::function<int()>;

/// A registered subcommand and what runs when it is chosen.
struct Command {
  CLI::App* options = nullptr;
  CommandRun run;
};

Command addAnalyzeCommand(CLI::App& parent);    ///< `sosvr analyze`
Command addBenchCommand(CLI::App& parent);      ///< `sosvr bench`
Command addCompareCommand(CLI::App& parent);    ///< `sosvr compare`
Command addEncodeCommand(CLI::App& parent);     ///< `sosvr encode`
Command addEvalCommand(CLI::App& parent);       ///< `sosvr eval`
Command addHmdCommand(CLI::App& parent);        ///< `sosvr hmd …`
Command addImportBlenderCommand(CLI::App& parent);  ///< `sosvr import-blender`
Command addMakeSceneCommand(CLI::App& parent);  ///< `sosvr make-scene`
Command addPlayCommand(CLI::App& parent);       ///< `sosvr play`
Command addProbeCommand(CLI::App& parent);      ///< `sosvr probe`
Command addSelfTestCommand(CLI::App& parent);   ///< `sosvr selftest`
Command addRenderCommand(CLI::App& parent);     ///< `sosvr render`
Command addSoakCommand(CLI::App& parent);       ///< `sosvr soak`
Command addStudyCommand(CLI::App& parent);      ///< `sosvr study …`
Command addViewCommand(CLI::App& parent);       ///< `sosvr view`
Command addXrCommand(CLI::App& parent);         ///< `sosvr xr` (the OpenXR application; without the loader, one line)

}  // namespace sosvr::app
