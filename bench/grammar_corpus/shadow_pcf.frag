#version 450 core
// Cascaded shadow lookup with PCF using shadow samplers.

#define CASCADES 3

layout(location = 0) in vec3 vWorldPos;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in float vViewZ;
layout(location = 0) out vec4 oColor;

layout(binding = 3) uniform sampler2DArrayShadow uShadowMap;

layout(std140, binding = 4) uniform Shadows {
    mat4 lightViewProj[CASCADES];
    vec4 splits;
    vec4 lightDir;
};

const vec2 kPoisson[4] = vec2[](
    vec2(-0.942016, -0.399062),
    vec2(0.945586, -0.768907),
    vec2(-0.094184, -0.929389),
    vec2(0.344959, 0.293878)
);

int pickCascade(float viewZ)
{
    int cascade = CASCADES - 1;
    for (int i = 0; i < CASCADES; ++i) {
        if (viewZ < splits[i]) {
            cascade = i;
            break;
        }
    }
    return cascade;
}

float shadowFactor(vec3 worldPos, vec3 n)
{
    int c = pickCascade(vViewZ);
    vec4 lp = lightViewProj[c] * vec4(worldPos + n * 0.02, 1.0);
    vec3 proj = lp.xyz / lp.w * 0.5 + 0.5;
    if (proj.z > 1.0)
        return 1.0;

    vec2 texel = 1.0 / vec2(textureSize(uShadowMap, 0).xy);
    float lit = 0.0;
    for (int i = 0; i < 4; i++)
        lit += texture(uShadowMap, vec4(proj.xy + kPoisson[i] * texel * 1.5, float(c), proj.z - 0.0015));
    return lit * 0.25;
}

void main()
{
    vec3 n = normalize(vNormal);
    float ndl = max(dot(n, -lightDir.xyz), 0.0);
    float s = ndl > 0.0 ? shadowFactor(vWorldPos, n) : 0.0;
    oColor = vec4(vec3(0.05 + 0.95 * ndl * s), 1.0);
}
