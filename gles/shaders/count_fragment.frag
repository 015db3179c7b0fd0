// One per fragment into an R32F target under additive blending: what a draw rasterizes, counted (FragmentCounter).
out float oCount;

void main() { oCount = 1.0; }
