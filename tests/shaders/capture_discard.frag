#version 330 core
// A discard inside a helper: where v < 0.5 the fragment is discarded after
// `seen` is assigned and before `kept` (in the helper) and `after` (in main).
in float v;
out vec4 frag_color;

float clip(float x) {
    float seen = x * 4.0;
    if (x < 0.5) discard;
    float kept = x + 2.0;
    return kept;
}

void main() {
    float k = clip(v);
    float after = v * 3.0;
    frag_color = vec4(after, k, 0.0, 1.0);
}
