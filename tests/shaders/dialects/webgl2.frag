#version 300 es
precision highp float;
precision lowp sampler2D;
in vec2 v_uv;
uniform sampler2D u_tex;
layout(location = 0) out vec4 fragColor;
void main() {
    vec2 halved = unpackHalf2x16(packHalf2x16(v_uv));
    vec4 texel = texture(u_tex, v_uv);
    fragColor = vec4(halved, texel.r, 1.0);
}
