// 1a. Each splat writes its distance from the eye; the depth test has already kept the nearest.
in float vDistance;
out float oDistance;

void main() { oDistance = vDistance; }
