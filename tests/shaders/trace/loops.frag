#version 330 core
// loops, break and continue, a switch, a do-while and a ternary
in vec2 v_uv;
out vec4 frag_color;

void main() {
    float acc = 0.0;
    for (int i = 0; i < 5; i++) {
        if (i == 1) continue;
        acc += v_uv.x * float(i);
        if (acc > 1.5) break;
    }
    int k = 0;
    do {
        k += 2;
    } while (k < 5);
    float scale = 1.0;
    switch (k) {
        case 6: scale = 0.5; break;
        default: scale = 2.0;
    }
    float side = v_uv.y > 0.5 ? 1.0 : -1.0;
    frag_color = vec4(acc * scale, side, float(k), 1.0);
}
