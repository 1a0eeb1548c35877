#version 330 core
// An early return in main: where v < 0.5 the fragment leaves before `after`
// is assigned; `before` is assigned at every pixel.
in float v;
out vec4 frag_color;

void main() {
    float before = v * 2.0;
    if (v < 0.5) {
        frag_color = vec4(before);
        return;
    }
    float after = v + 1.0;
    frag_color = vec4(after);
}
