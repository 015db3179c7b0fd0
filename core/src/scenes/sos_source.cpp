#include "sosvr/core/scenes/sos_source.hpp"

#include "sosvr/core/data/blender_import.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"

namespace sosvr {

SosSource openSosSource(const SosSourceRequest& request) {
  SosSource out;
  if (request.folder.empty()) {
    if (request.frame != 0) throw Error("frame " + std::to_string(request.frame) + " of a traced scene (it has frame 0 only; a sequence is read with --sos)");
    out.scene = makeBuiltinScene(request.scene);
    out.texels = toSosTexels(traceSos(*out.scene, SosParams{}, request.width, request.height, request.trace));
    out.traced = true;
    return out;
  }
  out.texels = readTexelsOrBlenderRender(request.folder, request.times, request.frame);
  const SosManifest& manifest = out.texels.manifest;
  // A moving scene's truth for this frame: the scene at the frame's time into its motion.
  if (!manifest.scene.empty()) out.scene = makeBuiltinScene(manifest.scene, manifest.sceneSeed, manifest.sceneSeconds(request.frame));
  else if (!request.needTruthFor.empty())
    throw Error(request.folder.string() + ": " + request.needTruthFor + " needs a dataset made from a built-in scene (sos.json has no \"scene\")");
  return out;
}

}  // namespace sosvr
