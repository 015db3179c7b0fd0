// A panel in the world seen by an eye (the headset's rating screen): where it lands in the eye image, against the
// CPU eye camera's rays, and what it shows.
#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "sosvr/gles/panel_pass.hpp"
#include "sosvr/gles/readback.hpp"

namespace sosvr::gles {
namespace {

// Whether the CPU eye ray of pixel (u, v) meets the panel (double precision).
bool hitsPanel(const EyeCamera& eye, const WorldPanel& panel, int u, int v) {
  const glm::dvec3 ray = eye.pixelRay(u, v), normal = glm::cross(panel.halfRight, panel.halfUp);
  const double t = glm::dot(panel.centre - eye.pose.position, normal) / glm::dot(ray, normal);
  if (!(t > 0.0)) return false;
  const glm::dvec3 q = eye.pose.position + t * ray - panel.centre;
  return std::abs(glm::dot(q, panel.halfRight) / glm::dot(panel.halfRight, panel.halfRight)) <= 1.0 &&
         std::abs(glm::dot(q, panel.halfUp) / glm::dot(panel.halfUp, panel.halfUp)) <= 1.0;
}

TEST(PanelPass, ThePanelCoversTheEyePixelsWhoseRaysMeetIt) {
  // A turned, offset eye looking at a panel 1.5 m ahead: every pixel agrees with the CPU camera except within a
  // pixel of the panel's edge (float32 rays).
  const EyeCamera eye{Pose{{0.03, 0.05, 0.1}, glm::angleAxis(0.2, glm::dvec3(0, 1, 0)) * glm::angleAxis(-0.1, glm::dvec3(1, 0, 0))},
                      Fov::symmetricDegrees(90, 90), 96, 80};
  const WorldPanel panel{{0.0, 0.0, -1.5}, {0.6, 0.0, 0.0}, {0.0, 0.35, 0.0}};
  ColorImage white(4, 4);
  for (float& v : white.rgb) v = 1.0f;
  const Texture2D image = uploadPanelImage(white);
  PanelPass pass;
  pass.render(eye, panel, image, glm::vec3(0.0f));
  const ColorImage out = readSrgb8Color(pass.target().framebuffer, eye.width, eye.height);
  int covered = 0, disagreements = 0;
  for (int v = 0; v < eye.height; ++v)
    for (int u = 0; u < eye.width; ++u) {
      const bool gpu = out.at(u, v).r > 0.5f, cpu = hitsPanel(eye, panel, u, v);
      covered += cpu;
      if (gpu == cpu) continue;
      // A disagreement is allowed only on the edge: a neighbour on the CPU side must differ.
      const bool edge = hitsPanel(eye, panel, u - 1, v) != cpu || hitsPanel(eye, panel, u + 1, v) != cpu ||
                        hitsPanel(eye, panel, u, v - 1) != cpu || hitsPanel(eye, panel, u, v + 1) != cpu;
      EXPECT_TRUE(edge) << u << "," << v;
      ++disagreements;
    }
  EXPECT_GT(covered, 500);  // about ±21° × ±13° of the ±45° view, off-centre
  EXPECT_LT(disagreements, covered / 50);
  EXPECT_NO_GL_ERROR();
}

TEST(PanelPass, ShowsTheImageTheRightWayUpAndTheBackgroundAroundIt) {
  // Top half red, bottom half blue; straight ahead, the eye's upper rows see red.
  ColorImage image(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) image.rgb[(static_cast<size_t>(y) * 8 + x) * 3 + (y < 4 ? 0 : 2)] = 1.0f;
  const EyeCamera eye{Pose{}, Fov::symmetricDegrees(90, 90), 64, 64};
  PanelPass pass;
  pass.render(eye, WorldPanel{{0, 0, -1}, {0.5, 0, 0}, {0, 0.5, 0}}, uploadPanelImage(image), glm::vec3(0.0f, 1.0f, 0.0f));
  const ColorImage out = readSrgb8Color(pass.target().framebuffer, 64, 64);
  EXPECT_GT(out.at(32, 20).r, 0.9f);  // above the middle: the image's top
  EXPECT_GT(out.at(32, 44).b, 0.9f);
  EXPECT_GT(out.at(2, 2).g, 0.9f);    // the panel spans ±26.6° of the ±45° view: the corner is background
}

}  // namespace
}  // namespace sosvr::gles
