#version 330 core
// Lab 3, diffuse light, in short names: which of a and b is the light's colour?
in vec3 N0;
uniform vec3 d;
uniform vec3 a;
uniform vec3 b;
out vec4 c;

void main() {
    float k = max(dot(normalize(N0), normalize(-d)), 0.0);
    c = vec4(k * a * b, 1.0);
}
