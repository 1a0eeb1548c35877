#version 330 core
// One swept float copied as it is, to see what each encoding does with each value.
in float t;
out vec4 frag_color;

void main() {
    float v = t;
    frag_color = vec4(v);
}
