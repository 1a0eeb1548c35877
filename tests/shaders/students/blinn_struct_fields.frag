#version 330 core
// A correct Blinn-Phong keeping its directions in a struct local written field by field.
struct Surface { vec3 n; vec3 l; vec3 v; vec3 h; };
in vec3 vNorm;
in vec3 vPos;
uniform vec3 uLight;
uniform vec3 uLightCol;
uniform vec3 uEye;
uniform vec3 uAmb;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShine;
out vec4 outColor;
void main() {
    Surface s;
    s.n = normalize(vNorm);
    s.l = normalize(uLight - vPos);
    s.v = normalize(uEye - vPos);
    s.h = normalize(s.l + s.v);
    float nl = max(dot(s.n, s.l), 0.0);
    float nh = max(dot(s.n, s.h), 0.0);
    vec3 amb = uAmb * uKd;
    vec3 dif = nl * uLightCol * uKd;
    float sp = nl > 0.0 ? pow(nh, uShine) : 0.0;
    vec3 spe = sp * uLightCol * uKs;
    outColor = vec4(amb + dif + spe, 1.0);
}
