#version 450
// Deferred G-buffer write: multiple render targets and normal encoding.

layout(location = 0) in vec3 vNormal;
layout(location = 1) centroid in vec2 vUv;
layout(location = 2) in vec3 vTangent;
layout(location = 3) flat in int vMaterial;

layout(location = 0) out vec4 gAlbedo;
layout(location = 1) out vec2 gNormal;
layout(location = 2) out vec4 gMaterial;

layout(binding = 0) uniform sampler2D uAlbedo;
layout(binding = 1) uniform sampler2D uNormal;
layout(binding = 2) uniform sampler2D uMetalRough;

uniform float uAlphaCutoff;

vec2 octWrap(vec2 v)
{
    return (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
}

vec2 encodeNormal(vec3 n)
{
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    n.xy = n.z >= 0.0 ? n.xy : octWrap(n.xy);
    return n.xy * 0.5 + 0.5;
}

void buildTbn(in vec3 normal, in vec3 tangent, out mat3 tbn)
{
    vec3 N = normalize(normal);
    vec3 T = normalize(tangent - dot(tangent, N) * N);
    vec3 B = cross(N, T);
    tbn = mat3(T, B, N);
}

void main()
{
    vec4 albedo = texture(uAlbedo, vUv);
    if (albedo.a < uAlphaCutoff)
        discard;

    mat3 tbn;
    buildTbn(vNormal, vTangent, tbn);
    vec3 n = tbn * (texture(uNormal, vUv).xyz * 2.0 - 1.0);
    vec2 mr = texture(uMetalRough, vUv).bg;

    gAlbedo = vec4(albedo.rgb, 1.0);
    gNormal = encodeNormal(normalize(n));
    gMaterial = vec4(mr, float(vMaterial) / 255.0, 0.0);
}
