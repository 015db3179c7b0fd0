// 1a. Each splat writes its distance from the eye; the depth test has already kept the nearest. The four hypotheses
// share one RGBA32F target, one channel each (the colour mask picks it), so the closing filters all four at once.
in float vDistance;
out vec4 oDistance;

void main() { oDistance = vec4(vDistance); }
