#version 330 core
// Linear-blend skinning with an output interface block.

#define MAX_BONES 64

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in ivec4 aBoneIds;
layout(location = 4) in vec4 aWeights;

uniform mat4 uBones[MAX_BONES];
uniform mat4 uModel;
uniform mat4 uViewProj;

out VS_OUT {
    vec3 worldPos;
    vec3 normal;
    vec2 uv;
} vs_out;

flat out int vDominantBone;

mat4 skinMatrix()
{
    mat4 m = mat4(0.0);
    float strongest = -1.0;
    for (int i = 0; i < 4; ++i) {
        int id = aBoneIds[i];
        if (id < 0 || id >= MAX_BONES)
            continue;
        m += uBones[id] * aWeights[i];
        if (aWeights[i] > strongest) {
            strongest = aWeights[i];
            vDominantBone = id;
        }
    }
    return strongest < 0.0 ? mat4(1.0) : m;
}

void main()
{
    vDominantBone = 0;
    mat4 skin = uModel * skinMatrix();
    vec4 world = skin * vec4(aPosition, 1.0);
    vs_out.worldPos = world.xyz;
    vs_out.normal = mat3(transpose(inverse(skin))) * aNormal;
    vs_out.uv = aUv;
    gl_Position = uViewProj * world;
}
