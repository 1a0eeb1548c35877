#version 450 core
// Uniform blocks: named instance, anonymous block, arrays of structs.

struct PointLight {
    vec4 positionRadius;
    vec4 colorIntensity;
};

layout(std140, binding = 0) uniform Camera {
    mat4 view;
    mat4 projection;
    vec4 position;
} camera;

layout(std140, binding = 1) uniform LightBlock {
    PointLight lights[8];
    int lightCount;
};

layout(std140, binding = 2) uniform Material {
    vec4 baseColor;
    float metallic;
    float roughness;
    vec2 padding;
} material;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

layout(location = 0) out vec4 outColor;

void main()
{
    vec3 n = normalize(inNormal);
    vec3 v = normalize(camera.position.xyz - inPosition);
    vec3 total = vec3(0.0);
    for (int i = 0; i < lightCount; i++) {
        PointLight pl = lights[i];
        vec3 l = pl.positionRadius.xyz - inPosition;
        float d = length(l);
        if (d > pl.positionRadius.w) continue;
        l /= d;
        float ndl = max(dot(n, l), 0.0);
        float rough = max(material.roughness, 0.04);
        float spec = pow(max(dot(reflect(-l, n), v), 0.0), 2.0 / (rough * rough));
        total += (material.baseColor.rgb * ndl + spec * (1.0 - material.metallic))
               * pl.colorIntensity.rgb * pl.colorIntensity.w;
    }
    outColor = vec4(total, material.baseColor.a);
}
