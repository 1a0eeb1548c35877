#version 330 core
// A helper that discards and then goes on (shaderdbg turns discard into a flag):
// what runs after the discard must not count as a hazard.
in float t;
out vec4 frag_color;

float root(float x) {
    if (x < 0.0) discard;
    return sqrt(x - 0.5);                           // @root
}

void main() {
    float r = root(t);
    frag_color = vec4(r);
}
