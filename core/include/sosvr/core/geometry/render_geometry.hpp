#pragma once
// The per-frame decisions of the renderer that the GLES passes and the CPU reference share: which hypotheses to use,
// what counts as far field, how large a splat is. One definition here; the shaders receive the results as uniforms
// or mirror the formula line by line (gles/shaders/splat.vert).
#include <array>
#include <vector>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"

namespace sosvr {

/// Indices into kPanoramas of the `count` panoramas (4, 2 or 1) whose nominal vantage point is nearest the eye. The
/// nominal vantage of panorama (e, s) for an eye looking at azimuth θ is e·ρ·t̂(θ) + (0, sλ, 0): where its rays
/// towards the view direction start.
std::vector<int> selectHypotheses(const SosParams& params, const Pose& eye, int count);

/// Distance beyond which a scene point's parallax between any ray origin and the eye stays under half an output
/// pixel: |eye − A| ≤ |eye| + ρ + λ, and the angle that baseline subtends at distance d is at most baseline / d.
double farFieldDistance(const SosParams& params, const EyeCamera& outputEye);

/// Angle of one output pixel at the image centre (radians), the finest angle the eye resolves.
double pixelAngle(const EyeCamera& eye);

/// Splat size in target pixels of a depth sample at elevation φ, distance d from its origin and t from the eye,
/// landing at tangent-plane coordinates (xn, yn) of a target with `pixelsPerTangent` pixels per unit tangent. The
/// sample spans `sampleAngle` radians at its origin; it covers sampleAngle·d/t radians from the eye, magnified by
/// 1 + xn² + yn² off axis.
int splatPointSize(double sampleAngle, double d, double t, double xn, double yn, double pixelsPerTangent, int maxSize);

/// The guard band around the binned splat target, in binned pixels per side: an eye pixel's closed value depends on
/// splat values up to 2·radius binned pixels beyond it (min then max filter), and a splat reaches maxPointSize / 2
/// beyond its centre, so no point centred outside the band can change a pixel that is read. That makes the result
/// the same whether a driver drops a wide point whose centre leaves the viewport (the GLES 3.0 rule) or clips its
/// fragments (Mesa's llvmpipe).
int splatGuardPixels(int maxPointSize, int closingRadius);

/// The angle between neighbouring depth samples with downsampling `factor` on a depth panorama of `grid`:
/// max(2π/w·cos φ, π/h)·factor.
double depthSampleAngle(int width, int height, double elevation, int factor);

}  // namespace sosvr
