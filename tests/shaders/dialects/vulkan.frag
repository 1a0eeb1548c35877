#version 450
#extension GL_ARB_separate_shader_objects : enable
layout(constant_id = 0) const int TAPS = 4;
layout(constant_id = 1) const float BIAS = 0.25;
layout(set = 0, binding = 0) uniform Material { vec4 tint; float scale; } material;
layout(set = 1, binding = 0) uniform sampler2D albedo;
layout(push_constant) uniform Push { layout(offset = 0) vec4 color; layout(offset = 16) float exposure; } pc;
layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;
void main() {
    float weights[TAPS];
    float total = 0.0;
    for (int i = 0; i < TAPS; ++i) { weights[i] = float(i + 1); total += weights[i]; }
    float level = total * material.scale + BIAS;
    vec4 lit = pc.color * level * pc.exposure;
    float row = gl_FragCoord.y;
    outColor = lit * texture(albedo, inUV) + material.tint;
}
