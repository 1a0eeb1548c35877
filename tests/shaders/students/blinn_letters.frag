#version 330 core
// A Blinn-Phong student who names everything with one letter, its uniforms in one declaration list.

in vec3 n;
in vec3 p;
uniform vec3 l, c, e, a, d, s;
uniform float k;
out vec4 o;

void main() {
    vec3 N = normalize(n);
    vec3 L = normalize(l - p);
    vec3 V = normalize(e - p);
    vec3 H = normalize(L + V);
    float x = max(dot(N, L), 0.0);
    float y = max(dot(N, H), 0.0);
    float z = x > 0.0 ? pow(y, k) : 0.0;
    o = vec4(a * d + x * c * d + z * c * s, 1.0);
}
