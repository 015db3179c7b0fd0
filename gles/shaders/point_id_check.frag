// checkPointIds (point_checks.hpp): the point's id + 1.
flat in uint vId;
out uint oId;

void main() { oId = vId; }
