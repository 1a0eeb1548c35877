#version 330 core
// As capture_discard.frag, with the discard in a void helper that hands its
// result back through an out parameter: where v < 0.5 the fragment is
// discarded after `seen` and before `kept` (in the helper) and `after` (in main).
in float v;
out vec4 frag_color;

void clip(float x, out float result) {
    float seen = x * 4.0;
    if (x < 0.5) {
        discard;
    }
    float kept = x + 2.0;
    result = kept;
}

void main() {
    float k;
    clip(v, k);
    float after = v * 3.0;
    frag_color = vec4(after, k, 0.0, 1.0);
}
