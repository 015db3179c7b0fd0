// The id of an attribute-less point, drawn by drawPointIds (sosvr/gles/point_draw.hpp, whose kPointsPerInstance is
// this file's twin): instances of kPointsPerInstance vertices, ids uPointBase + instance * kPointsPerInstance +
// vertex. Not one long glDrawArrays: Mesa 22.3's softpipe restarts gl_VertexID every 4096 vertices of one
// (docs/portability.md), and a headset's driver may have its own limits; per instance every driver counts from 0.
// Indexed draws pass their index as gl_VertexID (uPointBase 0, one instance).
uniform int uPointBase;
const int kPointsPerInstance = 1024;

int pointId() { return uPointBase + gl_InstanceID * kPointsPerInstance + gl_VertexID; }
