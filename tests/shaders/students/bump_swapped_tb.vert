#version 330 core
// a student's bump-mapping vertex stage (directional light): own names, T and B swapped in M_wt

in vec3 inPos;
in vec3 inNormal;
in vec4 inTangent;
in vec2 inUV;

uniform mat4 model;
uniform mat4 view;
uniform mat4 proj;
uniform mat3 normalMat;
uniform vec3 lightDir;

out vec2 uv;
out vec3 tangentLight;

void main()
{
    vec4 eyePos = view * (model * vec4(inPos, 1.0));
    vec3 N = normalize(normalMat * inNormal);
    vec3 T = normalize(normalMat * inTangent.xyz);
    vec3 B = cross(N, T) * inTangent.w;
    mat3 TBN = transpose(mat3(B, T, N));
    tangentLight = TBN * -lightDir;
    uv = inUV;
    gl_Position = proj * eyePos;
}
