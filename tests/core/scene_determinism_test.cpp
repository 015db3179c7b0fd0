// The built-in scenes are the same whatever compiles them: every measured figure (ground truth, the README's tables,
// the tests' bounds) assumes one scene per name and seed. C++ leaves the order of a call's arguments unspecified, so
// two random draws in one call gave gcc and clang different scenes until each draw had its own statement. Each
// scene's every shape and material, printed to 1e-6 and hashed, against the values gcc gives (CI checks them under
// clang in its sanitizer stage and on arm64 under qemu).
#include <cinttypes>
#include <cstdio>
#include <map>
#include <string>
#include <type_traits>
#include <variant>
#include <gtest/gtest.h>
#include "sosvr/core/scenes/builtin_scenes.hpp"

namespace sosvr {
namespace {

void put(std::string& out, double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.6f ", v == 0.0 ? 0.0 : v);  // -0 prints as 0
  out += text;
}
void put(std::string& out, const glm::dvec3& v) {
  for (int i = 0; i < 3; ++i) put(out, v[i]);
}

// Every parameter of every object and material, in order.
std::string sceneText(const Scene& scene) {
  std::string out;
  for (const SceneObject& object : scene.objects) {
    out.append(std::to_string(object.shape.index())).append(":");
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, Sphere>) put(out, s.centre), put(out, s.radius);
          else if constexpr (std::is_same_v<T, Box>) {
            put(out, s.centre), put(out, s.halfSize);
            for (int i = 0; i < 4; ++i) put(out, s.orientation[i]);
          } else if constexpr (std::is_same_v<T, Cylinder>) put(out, s.base), put(out, s.radius), put(out, s.height);
          else put(out, s.point), put(out, s.normal);
        },
        object.shape);
    out.append("m").append(std::to_string(object.material)).append("\n");
  }
  for (const Material& m : scene.materials) {
    out.append(std::to_string(static_cast<int>(m.texture.kind))).append(":");
    put(out, m.texture.colorA), put(out, m.texture.colorB), put(out, m.texture.scale), put(out, m.specular), put(out, m.shininess);
    out += "\n";
  }
  return out;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

TEST(SceneDeterminism, EachBuiltinSceneIsTheSameWhateverTheCompiler) {
  const std::map<std::string, std::uint64_t> expected = {
      {"study", 0x9f32778c9422197dull},   {"specular", 0x6dfbe6f667340de1ull}, {"room", 0x674bdc24c99c290aull},
      {"outdoor", 0xe3eaee18e4b28997ull}, {"corridor", 0xf42cdf3f77b44305ull}, {"thin", 0xc61fcd96c631da50ull},
  };
  for (const auto& info : builtinScenes()) {
    const std::string name(info.name);
    const std::uint64_t hash = fnv1a(sceneText(makeBuiltinScene(name)));
    std::printf("%s 0x%016" PRIx64 "ull\n", name.c_str(), hash);
    const auto it = expected.find(name);
    if (it == expected.end()) ADD_FAILURE() << "no expected hash for " << name;
    else EXPECT_EQ(hash, it->second) << name << ": not the scene gcc builds";
  }
}

}  // namespace
}  // namespace sosvr
