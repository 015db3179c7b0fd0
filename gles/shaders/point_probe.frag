// measurePointRasterOffset (point_raster.hpp): a covered pixel is white.
out vec4 oColor;

void main() { oColor = vec4(1.0); }
