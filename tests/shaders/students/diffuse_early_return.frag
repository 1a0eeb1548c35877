#version 330 core
// a student's diffuse, right: it leaves early where the surface faces away (the rest is black there anyway)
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
    if (NdotL <= 0.0) {
        outColor = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
    vec3 result = NdotL * Ld * Md;
    outColor = vec4(result, 1.0);
}
