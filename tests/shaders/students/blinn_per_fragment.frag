#version 330 core
// a student's Blinn-Phong lit per fragment, for a Phong-shading vertex stage (fragPos, fragNormal in eye space)

in vec3 fragPos;
in vec3 fragNormal;

uniform vec3 lightPos;
uniform vec3 lightColor;
uniform vec3 ambientLight;
uniform vec3 Kd;
uniform vec3 Ks;
uniform float shininess;

out vec4 outColor;

void main()
{
    vec3 N = normalize(fragNormal);
    vec3 L = normalize(lightPos - fragPos);
    vec3 V = normalize(-fragPos);
    vec3 H = normalize(L + V);
    float lambert = max(dot(N, L), 0.0);
    float sp = lambert > 0.0 ? pow(max(dot(N, H), 0.0), shininess) : 0.0;
    vec3 shade = ambientLight * Kd + lambert * lightColor * Kd + sp * lightColor * Ks;
    outColor = vec4(shade, 1.0);
}
