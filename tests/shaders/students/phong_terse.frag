#version 120
// A terse Phong student: one-letter names, max written as a ternary, the highlight's power inlined.

varying vec3 q;
varying vec3 w;
uniform vec3 P, C, E, A, D, K;
uniform float s;

void main() {
    vec3 n = normalize(q);
    vec3 l = normalize(P - w);
    vec3 v = normalize(E - w);
    vec3 r = reflect(-l, n);
    float a = dot(n, l) > 0.0 ? dot(n, l) : 0.0;
    float b = dot(r, v) > 0.0 ? dot(r, v) : 0.0;
    vec3 m = A * D;
    vec3 h = (a > 0.0 ? pow(b, s) : 0.0) * C * K;
    vec3 o = m + a * C * D + h;
    gl_FragColor = vec4(o, 1.0);
}
