#version 330 core
// a student's diffuse: own names, every step right
in vec3 vNormal;

uniform vec3 lightDir;
uniform vec3 Ld;
uniform vec3 Md;

out vec4 outColor;

void main()
{
    vec3 N = normalize(vNormal);
    vec3 L = normalize(-lightDir);
    float NdotL = max(dot(N, L), 0.0);
    vec3 result = NdotL * Ld * Md;
    outColor = vec4(result, 1.0);
}
