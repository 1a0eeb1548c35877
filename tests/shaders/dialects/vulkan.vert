#version 450
layout(location = 0) in vec3 inPosition;
layout(location = 0) out vec2 outUV;
layout(push_constant) uniform Push { mat4 mvp; } pc;
void main() {
    float index = float(gl_VertexIndex);
    float instance = float(gl_InstanceIndex);
    outUV = vec2(index, instance);
    gl_Position = pc.mvp * vec4(inPosition, 1.0);
}
