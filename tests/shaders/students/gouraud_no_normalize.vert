#version 330 core
// a student's Gouraud shading: the normal moved into eye space but not normalized

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 proj;
uniform mat3 normalMat;
uniform vec3 lightPos;
uniform vec3 lightColor;
uniform vec3 ambientLight;
uniform vec3 Kd;
uniform vec3 Ks;
uniform float shininess;

out vec3 shade;

vec3 blinnPhong(vec3 N, vec3 P)
{
    vec3 L = normalize(lightPos - P);
    vec3 V = normalize(-P);
    vec3 H = normalize(L + V);
    float lambert = max(dot(N, L), 0.0);
    float blinn = max(dot(N, H), 0.0);
    float sp = lambert > 0.0 ? pow(blinn, shininess) : 0.0;
    vec3 amb = ambientLight * Kd;
    vec3 diff = lambert * lightColor * Kd;
    vec3 spec = sp * lightColor * Ks;
    return amb + diff + spec;
}

void main()
{
    vec4 worldPos = model * vec4(inPosition, 1.0);
    vec4 eyePos = view * worldPos;
    vec3 N = normalMat * inNormal;
    shade = blinnPhong(N, eyePos.xyz);
    gl_Position = proj * eyePos;
}
