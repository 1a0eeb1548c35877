#version 120
// A correct GLSL 1.20 Blinn-Phong: varyings, single letters in one declaration list, steps inline.
varying vec3 nrm;
varying vec3 pos;
uniform vec3 l, c, e, a, d, s;
uniform float k;
void main() {
    vec3 N = normalize(nrm);
    vec3 L = normalize(l - pos);
    vec3 V = normalize(e - pos);
    vec3 H = normalize(L + V);
    float x = max(dot(N, L), 0.0);
    float y = max(dot(N, H), 0.0);
    float q = x > 0.0 ? pow(y, k) : 0.0;
    gl_FragColor = vec4(a * d + x * c * d + q * c * s, 1.0);
}
