#version 330 core
in vec2 v_uv;
out vec4 frag_color;

vec3 acc;

void add(float k) {
    acc += vec3(k);
}

void main() {
    acc = vec3(0.0);
    for (int i = 0; i < 4; i++) {
        add(float(i));
    }
    float total = acc.x;
    if (total > v_uv.x) {
        discard;
    }
    frag_color = vec4(total);
}
