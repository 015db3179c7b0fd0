// The closing's window over the splat target, shared by its mask (close_mask.frag) and its reduce
// (close_reduce.frag): an eye pixel's BIN x BIN binned pixels, each with its (2 RADIUS + 1)² window, read from
// base = the pixel's first binned pixel less RADIUS (the guard band keeps every window inside the target).
//   PACKED: the splat target holds every hypothesis, distance k in channel k (kNoDistance: none);
//   else:   one hypothesis, read from the splat's depth buffer itself, which holds t / (t + 1) (1.0: none).
#include "no_distance.glsl"
#ifndef RADIUS
#define RADIUS 2
#endif
#ifndef BIN
#define BIN 2
#endif

uniform highp sampler2D uSplat;
uniform int uOffset;  // guard band, binned pixels

#ifdef PACKED
#define VALUE vec4
#define READ(texel) texelFetch(uSplat, texel, 0)
#define NONE(value) all(greaterThanEqual(value, vec4(kFiniteLimit)))
const vec4 kNone = vec4(kNoDistance);
#else
#define VALUE float
#define READ(texel) texelFetch(uSplat, texel, 0).r
#define NONE(value) !((value) < 1.0)
const float kNone = 1.0;
#endif

const int kSpan = BIN + 2 * RADIUS;

ivec2 windowBase() { return ivec2(gl_FragCoord.xy) * BIN + (uOffset - RADIUS); }

// The texels of rows and columns BIN - 1 .. 2 RADIUS lie in every one of the pixel's windows (when there are such
// texels: RADIUS 0 at BIN 2 has none). max is monotonic, so where one of them holds no distance, every window's max
// holds none, and so does their min: that one read settles the pixel (ClosingPass::hasSharedTexel).
#if BIN - 1 <= 2 * RADIUS
#define SHARED_TEXEL ivec2((BIN - 1 + 2 * RADIUS) / 2)
#endif
