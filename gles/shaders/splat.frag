// 1a. The depth test keeps each binned pixel's nearest splat. PACKED: its distance goes into this hypothesis's
// channel of the shared target (the colour mask picks it). Otherwise the depth buffer alone holds the distance, as
// t / (t + 1) (see splat.vert), and no colour target is written or kept.
#ifdef PACKED
in float vDistance;
out vec4 oDistance;

void main() { oDistance = vec4(vDistance); }
#else
void main() {}
#endif
