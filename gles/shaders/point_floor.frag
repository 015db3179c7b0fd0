// The point floor's fragments: one constant write each.
out vec4 oColor;

void main() { oColor = vec4(1.0); }
