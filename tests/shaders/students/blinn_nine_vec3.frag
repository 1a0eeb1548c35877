#version 330 core
// A correct Blinn-Phong with nine vec3 uniforms in one list, three of them a decoy (60,480 ways to assign).
in vec3 n0;
in vec3 p;
uniform vec3 t1, l, t2, c, e, t3, a, d, s;
uniform float k;
out vec4 o;
void main() {
    vec3 N = normalize(n0);
    vec3 L = normalize(l - p);
    vec3 V = normalize(e - p);
    vec3 H = normalize(L + V);
    vec3 unused = t1 * t2 + t3;
    float x = max(dot(N, L), 0.0);
    float y = max(dot(N, H), 0.0);
    vec3 A = a * d;
    vec3 D = x * c * d;
    float q = x > 0.0 ? pow(y, k) : 0.0;
    vec3 S = q * c * s;
    o = vec4(A + D + S, 1.0);
}
