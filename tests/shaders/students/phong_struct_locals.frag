#version 330 core
// A Phong student who keeps the vectors in one struct, written member by member.

struct Geometry {
    vec3 n;
    vec3 l;
    vec3 v;
    vec3 r;
};

in vec3 fragNormal;
in vec3 fragPos;
uniform vec3 lightPos;
uniform vec3 lightCol;
uniform vec3 camPos;
uniform vec3 ambientLight;
uniform vec3 kd;
uniform vec3 ks;
uniform float shine;
out vec4 outColor;

void main() {
    Geometry g;
    g.n = normalize(fragNormal);
    g.l = normalize(lightPos - fragPos);
    g.v = normalize(camPos - fragPos);
    g.r = reflect(-g.l, g.n);
    float lambert = max(dot(g.n, g.l), 0.0);
    float rv = max(dot(g.r, g.v), 0.0);
    vec3 amb = ambientLight * kd;
    vec3 dif = lambert * lightCol * kd;
    float sp = lambert > 0.0 ? pow(rv, shine) : 0.0;
    vec3 spe = sp * lightCol * ks;
    outColor = vec4(amb + dif + spe, 1.0);
}
