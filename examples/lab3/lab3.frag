#version 330 core
// Lab 3, diffuse light: a student's own names
in vec3 fragNormal;

uniform vec3 uLightDirection;
uniform vec3 uLightDiffuse;
uniform vec3 uMaterialDiffuse;

out vec4 fragColour;

void main()
{
    vec3 n = normalize(fragNormal);
    vec3 toLight = normalize(-uLightDirection);
    float lambert = max(dot(n, toLight), 0.0);
    fragColour = vec4(lambert * uLightDiffuse * uMaterialDiffuse, 1.0);
}
