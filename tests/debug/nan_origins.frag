#version 330 core
in vec2 v_uv;
uniform vec3 u_dir;
out vec4 frag_color;

vec3 unit(vec3 v) {
    vec3 u = normalize(v);
    return u;
}

float twice(float a) {
    float b = a * 2.0;
    return b;
}

void main() {
    vec3 d = unit(u_dir);
    float k = d.x + 1.0;
    float z = twice(k);
    float w = log(-v_uv.x);
    float c = w + z;
    frag_color = vec4(c, k, z, 1.0);
}
