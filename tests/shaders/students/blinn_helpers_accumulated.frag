#version 330 core
// A correct Blinn-Phong with helpers (a direction, a clamped cosine) and the colour summed into one variable.
in vec3 vN;
in vec3 vP;
uniform vec3 LP, LC, EP, AMB, KD, KS;
uniform float SH;
out vec4 col;
vec3 dirTo(vec3 from, vec3 to) { return normalize(to - from); }
float lambert(vec3 n, vec3 l) { return max(dot(n, l), 0.0); }
void main() {
    vec3 n = normalize(vN);
    vec3 l = dirTo(vP, LP);
    vec3 v = dirTo(vP, EP);
    vec3 h = normalize(l + v);
    float nl = lambert(n, l);
    float nh = lambert(n, h);
    vec3 result = AMB * KD;
    result += nl * LC * KD;
    float p = nl > 0.0 ? pow(nh, SH) : 0.0;
    result += p * LC * KS;
    col = vec4(result, 1.0);
}
