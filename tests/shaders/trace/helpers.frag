#version 330 core
// nested helpers, out and inout parameters, early returns, a discard inside a helper
in vec2 v_uv;
uniform float u_limit;
out vec4 frag_color;

float square(float x) {
    return x * x;
}

void split(float v, out float whole, inout float rest) {
    whole = floor(v);
    rest += fract(v);
}

float shade(float x) {
    if (x < 0.0) return 0.0;
    float s = square(x) + square(0.5 * x);
    return s;
}

void reject(float v) {
    if (v > u_limit) discard;
}

void main() {
    vec2 p = v_uv * 3.0;
    float whole;
    float rest = 0.25;
    split(p.x, whole, rest);
    float s = shade(p.y - 1.0);
    reject(s);
    if (whole > 1.5) {
        frag_color = vec4(1.0, 0.0, 0.0, 1.0);
        return;
    }
    mat2 m = mat2(s, rest, whole, 1.0);
    bvec2 b = greaterThan(p, vec2(1.0));
    ivec3 iv = ivec3(int(whole), -3, 7);
    frag_color = vec4(m[0], float(b.x), float(iv.y));
}
