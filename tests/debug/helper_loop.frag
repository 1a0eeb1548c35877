#version 330 core
in vec2 v_uv;
uniform float u_gain;
uniform vec3 u_dir;
out vec4 frag_color;

struct Light { vec3 color; float k; };

float shade(float x, out float sq) {
    sq = x * x;
    float r = sq * u_gain;
    return r;
}

void main() {
    Light light = Light(vec3(0.5, 0.25, 1.0), 2.0);
    mat2 m = mat2(1.0, 2.0, 3.0, 4.0);
    float acc = 0.0;
    for (int i = 0; i < 3; i++) {
        float sq;
        float s = shade(v_uv.x + float(i), sq);
        acc += s;
    }
    vec3 d = normalize(u_dir);
    frag_color = vec4(acc * light.k, d.xy, m[1][0]);
}
