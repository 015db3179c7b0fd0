// 2. Backward lookup and merge: for each eye pixel and hypothesis, P = eye + t * ray is inverted into that panorama
// and its colour read; beyond a relative depth tolerance the nearest wins, within it the candidates blend with
// softmax(-beta * |eye - A_k|) weights. An empty hypothesis is far field only where the panorama's own depth in that
// direction is far; otherwise it is a hole of that hypothesis (sampling it would paint a ghost of the occluder).
// One program per class of pixels (MERGE_CLASS), drawn under the stencil the hypotheses pass wrote (1 where any
// hypothesis holds a distance), so that no pixel pays for work that cannot change it:
//   kClassFar:  no hypothesis holds a distance: every candidate is read by direction, no inverse map;
//   kClassAll:  the rest, the whole merge.
// kClassFar computes exactly what kClassAll computes for its pixels. (A class for pixels with one finite hypothesis
// was measured and dropped: its fallback where the inverse map fails needs a discard, and a discard turns llvmpipe's
// early stencil rejection off, so each of its draws cost a full-screen pass.)
#include "sos_geometry.glsl"
#include "panorama_sampling.glsl"
#include "no_distance.glsl"
#include "depth_decoding.glsl"
#include "eye_ray.glsl"
#include "coverage.glsl"

#define kClassFar 0
#define kClassAll 1
#ifndef MERGE_CLASS
#define MERGE_CLASS kClassAll
#endif

uniform SosGeometry uSos;
uniform mat3 uEyeToWorld;
uniform vec3 uEyePosition;
uniform vec4 uTangents;  // tan(left), tan(right), tan(up), tan(down)
uniform vec2 uSize;
// Compiled-in variants (a software rasterizer runs both sides of a branch, so unused work must not exist):
// HYPOTHESES = slots in use (1, 2 or 4), FILTER = kFilterNearest / kFilterBilinear / kFilterBicubic.
#ifndef HYPOTHESES
#define HYPOTHESES 4
#endif
#ifndef FILTER
#define FILTER kFilterBicubic
#endif
uniform vec2 uPanorama[4];
uniform highp sampler2D uHypotheses;  // RGBA32F: channel k = closed distance of hypothesis slot k
uniform highp sampler2D uColor0;
uniform highp sampler2D uColor1;
uniform highp sampler2D uColor2;
uniform highp sampler2D uColor3;
uniform DEPTH_SAMPLER uDepth0;
uniform DEPTH_SAMPLER uDepth1;
uniform DEPTH_SAMPLER uDepth2;
uniform DEPTH_SAMPLER uDepth3;
uniform float uBeta;
uniform float uTolerance;
uniform float uFarDistance;
uniform int uSkipFar;
#ifndef REFINE
#define REFINE 0
#endif
// FOOTPRINT (RenderSettings::footprint): whether a lookup reads the colour panoramas' mip chain.
#define kFootprintOff 0
#define kFootprintTrilinear 1
#ifndef FOOTPRINT
#define FOOTPRINT kFootprintOff
#endif

layout(location = 0) out vec4 oColor;     // linear rgb, a = coverage (coverage.glsl)
layout(location = 1) out float oDistance; // merged distance, kNoDistance for far field and holes

const float kEmpty = kFiniteLimit;

struct Candidate {
  vec3 color;
  float t;       // kNoDistance: far field
  vec3 origin;   // A_k
  bool valid;
  bool clean;    // far field whose whole 2 x 2 depth footprint is far: its colour cannot hold an occluder's edge
};

bool isFar(float d) { return d >= kEmpty || (uSkipFar == 1 && d > uFarDistance); }

float depthTexel(DEPTH_SAMPLER depth, ivec2 size, int x, int y) { return decodeDepth(depth, panoramaTexel(size, x, y)); }


// Depth at continuous coordinates, as core's interpolatedDepth: bilinear where the 2 x 2 texels agree within the
// tolerance, the nearest texel otherwise.
float interpolatedDepth(DEPTH_SAMPLER depth, ivec2 size, vec2 xy) {
  vec2 s = xy - 0.5;
  ivec2 base = ivec2(floor(s));
  vec2 f = s - vec2(base);
  float d00 = depthTexel(depth, size, base.x, base.y), d10 = depthTexel(depth, size, base.x + 1, base.y);
  float d01 = depthTexel(depth, size, base.x, base.y + 1), d11 = depthTexel(depth, size, base.x + 1, base.y + 1);
  float lo = min(min(d00, d10), min(d01, d11)), hi = max(max(d00, d10), max(d01, d11));
  if (!(hi < kEmpty) || hi > lo * (1.0 + uTolerance)) return depthTexel(depth, size, int(floor(xy.x)), int(floor(xy.y)));
  return mix(mix(d00, d10, f.x), mix(d01, d11, f.x), f.y);
}

// The inverse map of eye + t * ray into a panorama (and the optional refinement): where hypothesis t reads its colour.
void locateFinite(inout Candidate c, inout vec2 angles, float t, DEPTH_SAMPLER depth, vec2 panorama, vec3 ray) {
  vec4 s = sosInverseMap(uSos, panorama, vec4(uEyePosition + t * ray, 1.0));
  c.valid = s.w != 0.0;
  // Move t onto the panorama's own depth surface (a splat carries its centre's distance over its footprint).
#if REFINE > 0
  ivec2 size = textureSize(depth, 0);
  for (int i = 0; i < REFINE; ++i) {
    float d = interpolatedDepth(depth, size, sosPixelOf(vec2(size), s.x, s.y));
    vec3 q = sosRayOrigin(uSos, panorama, s.x, s.y) + d * sosRayDirection(s.x, s.y);
    float refined = dot(q - uEyePosition, ray);
    if (!(d < kEmpty) || !(refined > 0.0) || abs(refined - t) > uTolerance * t) break;
    vec4 next = sosInverseMap(uSos, panorama, vec4(uEyePosition + refined * ray, 1.0));
    if (next.w == 0.0) break;
    t = refined;
    s = next;
  }
#endif
  c.t = t;
  angles = s.xy;
}

// An empty hypothesis reads by direction: valid where the panorama's own depth there is far, clean where its whole
// 2 x 2 footprint is.
// The texel under the direction is one of the footprint's four (floor(xy) is corner or corner + 1 on each axis), so
// four reads answer both. Every panorama's depth has one size, so the far-field class finds the four texels once.
struct FarFootprint {
  ivec2 t00, t10, t01, t11;  // wrapped and clamped
  bvec2 second;              // the texel under the direction: t1* on x, t*1 on y
};

FarFootprint farFootprint(ivec2 size, vec2 direction) {
  vec2 xy = sosPixelOf(vec2(size), direction.x, direction.y);
  ivec2 corner = ivec2(floor(xy - 0.5));
  FarFootprint f;
  f.second = greaterThan(ivec2(floor(xy)), corner);
  f.t00 = panoramaTexel(size, corner.x, corner.y);
  f.t10 = panoramaTexel(size, corner.x + 1, corner.y);
  f.t01 = panoramaTexel(size, corner.x, corner.y + 1);
  f.t11 = panoramaTexel(size, corner.x + 1, corner.y + 1);
  return f;
}

void locateFarAt(inout Candidate c, DEPTH_SAMPLER depth, FarFootprint f) {
  bool far00 = isFar(decodeDepth(depth, f.t00)), far10 = isFar(decodeDepth(depth, f.t10));
  bool far01 = isFar(decodeDepth(depth, f.t01)), far11 = isFar(decodeDepth(depth, f.t11));
  c.valid = f.second.y ? (f.second.x ? far11 : far01) : (f.second.x ? far10 : far00);
  c.clean = far00 && far10 && far01 && far11;
}

void locateFar(inout Candidate c, DEPTH_SAMPLER depth, vec2 direction) {
  locateFarAt(c, depth, farFootprint(textureSize(depth, 0), direction));
}

#if FOOTPRINT != kFootprintOff
// A lookup's screen-space derivative in level-0 texels, made a measure of solid angle: across the azimuth seam a
// neighbour's x is a whole width away (unwrapped), and an x texel spans cos(elevation) of a y texel's angle (the
// equirectangular map is oversampled in x towards the poles; GL's rule on raw texels would blur the pole in y).
vec2 angularTexels(vec2 d, vec2 xy, vec2 size) {
  float unwrapped = d.x - size.x * floor(d.x / size.x + 0.5);
  return vec2(unwrapped * 2.0 * size.y / size.x * sin(kSosPi * xy.y / size.y), d.y);
}

// The level a lookup reads: log2 of the level-0 texels an eye pixel covers there, from its screen-space derivatives
// in angular texels (GL's isotropic rule: the longer axis), less one. The chain is box-filtered and each level is
// then read through the hardware's bilinear filter, which widens it again: the level whose texel is half the
// footprint measured best
// against 8 x 8 supersampled truth (study, room, outdoor at 3-10 texels per eye pixel: 23.3, 38.2, 30.2 dB; at the
// footprint itself 21.3, 37.6, 27.7; a quarter of it 22.8, 39.2, 29.6; level 0 alone 18.8, 28.6, 25.4).
// Where the quad's neighbour on an axis read another surface (its distance differs beyond the tolerance, or it is far
// field, or its inverse map failed) that axis's derivative spans the edge, not the pixel: the direction's is used.
// `directionFootprint2` = squared lengths of the direction lookup's derivatives, per axis.
float footprintLod(vec2 xy, float t, bool valid, vec2 size, vec2 directionFootprint2) {
  vec2 dx = angularTexels(dFdx(xy), xy, size), dy = angularTexels(dFdy(xy), xy, size);
  float invalid = valid ? 0.0 : 1.0;
  bool sameX = abs(dFdx(t)) <= uTolerance * t && dFdx(invalid) == 0.0;
  bool sameY = abs(dFdy(t)) <= uTolerance * t && dFdy(invalid) == 0.0;
  float rx = sameX ? dot(dx, dx) : directionFootprint2.x;
  float ry = sameY ? dot(dy, dy) : directionFootprint2.y;
  return 0.5 * log2(max(max(rx, ry), 1e-12)) - 1.0;
}

// The hardware's trilinear filter at the footprint's level, on normalised coordinates, blended in from level 0's own
// read over the first level so that nothing steps where the footprint crosses two texels. (The filter knob's taps
// are not used at coarser levels: llvmpipe takes one explicit level per 2 x 2 quad, and texel coordinates computed
// for another level would read the wrong texels; normalised ones stay right at any level.)
// Where no pixel of a SIMD group covers two texels a GPU skips the trilinear read, so there the knob costs nothing
// where it changes nothing (llvmpipe runs a branch that no lane takes: see close_mask.frag; the explicit level needs
// no derivatives inside it; GL clamps it to the chain's last level).
vec3 sampleFootprint(highp sampler2D color, PanoramaTaps taps, vec2 xy, float lod) {
  vec3 level0 = sampleTaps(color, taps, FILTER);
  if (!(lod > 0.0)) return level0;
  vec3 prefiltered = textureLod(color, xy / vec2(textureSize(color, 0)), lod).rgb;
  return mix(level0, prefiltered, min(lod, 1.0));
}
#endif

// Called in uniform control flow (every pixel of a quad reaches it), so that the footprint's derivatives exist.
// `xy`: where `angles` falls in the colour panorama; `taps`: the filter's reads there.
void readColorAt(inout Candidate c, highp sampler2D color, vec2 panorama, vec2 angles, vec2 xy, PanoramaTaps taps,
                 vec2 directionFootprint2) {
  c.origin = sosRayOrigin(uSos, panorama, angles.x, angles.y);
#if FOOTPRINT == kFootprintOff
  c.color = sampleTaps(color, taps, FILTER);
#else
  float lod = footprintLod(xy, c.t, c.valid, vec2(textureSize(color, 0)), directionFootprint2);
  c.color = sampleFootprint(color, taps, xy, lod);
#endif
}

void readColor(inout Candidate c, highp sampler2D color, vec2 panorama, vec2 angles, vec2 directionFootprint2) {
  ivec2 size = textureSize(color, 0);
  vec2 xy = sosPixelOf(vec2(size), angles.x, angles.y);
  readColorAt(c, color, panorama, angles, xy, panoramaTaps(size, xy, FILTER), directionFootprint2);
}

Candidate emptyCandidate() {
  Candidate c;
  c.t = kNoDistance;
  c.clean = false;
  c.valid = false;
  return c;
}

// Hypothesis t of a panorama: located by inverse map or by direction, then one colour read either way.
Candidate evaluate(float t, highp sampler2D color, DEPTH_SAMPLER depth, vec2 panorama, vec3 ray, vec2 direction,
                   vec2 directionFootprint2) {
  Candidate c = emptyCandidate();
  vec2 angles = direction;
  if (t < kEmpty) locateFinite(c, angles, t, depth, panorama, ray);
  else locateFar(c, depth, direction);
  readColor(c, color, panorama, angles, directionFootprint2);
  return c;
}

// The far-field class: every panorama read by direction, at the texels and taps found once for all four (every
// panorama has one size, and every depth one size).
Candidate evaluateFar(highp sampler2D color, DEPTH_SAMPLER depth, vec2 panorama, vec2 direction, FarFootprint footprint, vec2 xy,
                      PanoramaTaps taps, vec2 directionFootprint2) {
  Candidate c = emptyCandidate();
  locateFarAt(c, depth, footprint);
  readColorAt(c, color, panorama, direction, xy, taps, directionFootprint2);
  return c;
}

void main() {
  vec3 ray = eyeRay(uEyeToWorld, uTangents, uSize, gl_FragCoord.xy);
  // Elevation through atan, not asin: llvmpipe's asin is good to only ~1e-4 rad.
  vec2 direction = vec2(atan(ray.x, -ray.z), atan(ray.y, length(ray.xz)));
  vec4 t = texelFetch(uHypotheses, ivec2(gl_FragCoord.xy), 0);
#if FOOTPRINT != kFootprintOff
  vec2 size0 = vec2(textureSize(uColor0, 0));  // every panorama has one size
  vec2 directionXY = sosPixelOf(size0, direction.x, direction.y);
  vec2 ddx = angularTexels(dFdx(directionXY), directionXY, size0), ddy = angularTexels(dFdy(directionXY), directionXY, size0);
  vec2 f2 = vec2(dot(ddx, ddx), dot(ddy, ddy));
#else
  vec2 f2 = vec2(0.0);
#endif
  Candidate c[HYPOTHESES];
#if MERGE_CLASS == kClassFar
  FarFootprint footprint = farFootprint(textureSize(uDepth0, 0), direction);
  ivec2 colorSize = textureSize(uColor0, 0);
  vec2 xy = sosPixelOf(vec2(colorSize), direction.x, direction.y);
  PanoramaTaps taps = panoramaTaps(colorSize, xy, FILTER);
  c[0] = evaluateFar(uColor0, uDepth0, uPanorama[0], direction, footprint, xy, taps, f2);
#if HYPOTHESES > 1
  c[1] = evaluateFar(uColor1, uDepth1, uPanorama[1], direction, footprint, xy, taps, f2);
#endif
#if HYPOTHESES > 2
  c[2] = evaluateFar(uColor2, uDepth2, uPanorama[2], direction, footprint, xy, taps, f2);
  c[3] = evaluateFar(uColor3, uDepth3, uPanorama[3], direction, footprint, xy, taps, f2);
#endif
#else
  c[0] = evaluate(t.x, uColor0, uDepth0, uPanorama[0], ray, direction, f2);
#if HYPOTHESES > 1
  c[1] = evaluate(t.y, uColor1, uDepth1, uPanorama[1], ray, direction, f2);
#endif
#if HYPOTHESES > 2
  c[2] = evaluate(t.z, uColor2, uDepth2, uPanorama[2], ray, direction, f2);
  c[3] = evaluate(t.w, uColor3, uDepth3, uPanorama[3], ray, direction, f2);
#endif
#endif
  float nearest = kNoDistance;
  bool any = false;
  bool anyClean = false;
  for (int k = 0; k < HYPOTHESES; ++k) {
    if (!c[k].valid) continue;
    any = true;
    anyClean = anyClean || c[k].clean;
    nearest = min(nearest, c[k].t);
  }
  if (!any) {
    oColor = vec4(vec3(0.0), kHole);
    oDistance = kNoDistance;
    return;
  }
  // Finite candidates compete by depth; far-field ones blend only when no finite one exists, and then the clean ones
  // (away from any occluder's edge in their panorama) when there are such.
  float limit = nearest < kEmpty ? nearest * (1.0 + uTolerance) : kNoDistance;
  for (int k = 0; k < HYPOTHESES; ++k) c[k].valid = c[k].valid && (nearest < kEmpty || c[k].clean || !anyClean);
  // Softmax shifted by the smallest distance, as the CPU reference, so no weight underflows.
  float closest = kNoDistance;
  for (int k = 0; k < HYPOTHESES; ++k) {
    if (!c[k].valid || c[k].t > limit) continue;
    closest = min(closest, length(uEyePosition - c[k].origin));
  }
  vec3 sum = vec3(0.0);
  float weights = 0.0;
  for (int k = 0; k < HYPOTHESES; ++k) {
    if (!c[k].valid || c[k].t > limit) continue;
    float w = exp(-uBeta * (length(uEyePosition - c[k].origin) - closest));
    sum += w * c[k].color;
    weights += w;
  }
  oColor = vec4(sum / weights, kCovered);
  oDistance = nearest;
}
