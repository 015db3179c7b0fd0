// `sosvr xr` where sosvr was built without the OpenXR loader: the command exists and says what is missing.
#include "command.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr::app {

Command addXrCommand(CLI::App& parent) {
  CLI::App* sub = parent.add_subcommand("xr", "Run as an OpenXR application (this build has no OpenXR loader)");
  sub->allow_extras();
  return {sub, []() -> int { throw Error("this sosvr was built without the OpenXR loader (install libopenxr-dev and rebuild)"); }};
}

}  // namespace sosvr::app
