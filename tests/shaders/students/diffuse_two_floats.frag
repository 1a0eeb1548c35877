#version 330 core
// a student's diffuse, N never normalized, and a second float beside N·L
in vec3 vNormal;

uniform vec3 lightDir;
uniform vec3 Ld;
uniform vec3 Md;

out vec4 outColor;

void main()
{
    vec3 N = vNormal;
    vec3 L = normalize(-lightDir);
    float facing = dot(N, N);
    float shade = max(dot(N, L), 0.0);
    vec3 result = shade * Ld * Md;
    outColor = vec4(result, 1.0);
}
