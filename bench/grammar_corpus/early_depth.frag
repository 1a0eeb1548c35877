#version 450
// Early depth test with explicit bindings and LOD sampling.

layout(early_fragment_tests) in;

layout(location = 0) in vec2 vUv;
layout(location = 1) in float vViewDepth;

layout(location = 0) out vec4 oColor;

layout(binding = 0) uniform sampler2D uColorTex;
layout(binding = 1) uniform samplerCube uEnvMap;

layout(location = 0) uniform float uRoughness;
layout(location = 1) uniform vec3 uViewDir;

void main()
{
    float maxLod = float(textureQueryLevels(uEnvMap) - 1);
    vec3 env = textureLod(uEnvMap, reflect(uViewDir, vec3(0.0, 1.0, 0.0)), uRoughness * maxLod).rgb;
    vec4 base = textureLod(uColorTex, vUv, 0.0);
    ivec2 size = textureSize(uColorTex, 0);
    vec4 texel = texelFetch(uColorTex, ivec2(vUv * vec2(size)), 0);
    float fog = 1.0 - exp(-vViewDepth * 0.02);
    oColor = vec4(mix(base.rgb * env + texel.rgb * 0.1, vec3(0.6, 0.7, 0.8), fog), base.a);
}
