#version 330 core
in vec2 v_uv;
out vec4 frag_color;

void main() {
    float x = v_uv.x * 6.0;
    float y = 0.0;
    float w = (y = x + 2.0) * 0.5;        // y is assigned inside w's initializer
    float e = 0.0;
    for (int n = 0; n < 3; n++, e += 2.0) {}
    {
        float x = 100.0;                  // a block's own x, shadowing line 6's
        w += x;
    }
    frag_color = vec4(x, y, w, e);
}
