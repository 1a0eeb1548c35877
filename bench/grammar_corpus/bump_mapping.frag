#version 330 core
// Tangent-space normal mapping with parallax offset.

in VertexData {
    vec3 worldPos;
    vec2 uv;
    mat3 tbn;
} fs_in;

layout(location = 0) out vec4 outColor;

uniform sampler2D uDiffuseMap;
uniform sampler2D uNormalMap;
uniform sampler2D uHeightMap;
uniform vec3 uLightPos;
uniform vec3 uViewPos;
uniform float uHeightScale;

vec2 parallaxOffset(vec2 uv, vec3 viewDirTS)
{
    const float minLayers = 8.0;
    const float maxLayers = 32.0;
    float numLayers = mix(maxLayers, minLayers, abs(dot(vec3(0.0, 0.0, 1.0), viewDirTS)));
    float layerDepth = 1.0 / numLayers;
    float currentDepth = 0.0;
    vec2 delta = viewDirTS.xy / viewDirTS.z * uHeightScale / numLayers;

    vec2 cur = uv;
    float sampled = texture(uHeightMap, cur).r;
    while (currentDepth < sampled) {
        cur -= delta;
        sampled = texture(uHeightMap, cur).r;
        currentDepth += layerDepth;
    }
    return cur;
}

void perturbNormal(inout vec3 n, vec2 uv)
{
    vec3 tangentNormal = texture(uNormalMap, uv).xyz * 2.0 - 1.0;
    n = normalize(fs_in.tbn * tangentNormal);
}

void main()
{
    mat3 toTangent = transpose(fs_in.tbn);
    vec3 viewDirTS = normalize(toTangent * (uViewPos - fs_in.worldPos));
    vec2 uv = parallaxOffset(fs_in.uv, viewDirTS);
    if (uv.x > 1.0 || uv.y > 1.0 || uv.x < 0.0 || uv.y < 0.0)
        discard;

    vec3 N = fs_in.tbn[2];
    perturbNormal(N, uv);

    vec3 L = normalize(uLightPos - fs_in.worldPos);
    vec3 V = normalize(uViewPos - fs_in.worldPos);
    vec3 H = normalize(L + V);

    vec3 base = texture(uDiffuseMap, uv).rgb;
    vec3 ambient = 0.1 * base;
    vec3 diffuse = max(dot(L, N), 0.0) * base;
    vec3 specular = vec3(0.2) * pow(max(dot(N, H), 0.0), 32.0);
    outColor = vec4(ambient + diffuse + specular, 1.0);
}
