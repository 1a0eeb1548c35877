#version 450
// Attribute-less fullscreen triangle using gl_VertexID and a const array.

layout(location = 0) out vec2 vUv;
layout(location = 1) out flat int vLayer;

layout(location = 0) uniform int uLayer;

const vec2 kCorners[3] = vec2[](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));

out gl_PerVertex {
    vec4 gl_Position;
};

void main()
{
    vec2 p = kCorners[gl_VertexID % 3];
    vUv = p * 0.5 + 0.5;
    vLayer = uLayer;
    gl_Position = vec4(p, 0.0, 1.0);
}
