#version 330 core
// a student's Phong: own names, the half vector (Blinn-Phong's N·H) where R·V is asked

in vec3 fragNormal;
in vec3 fragPos;

uniform vec3 lightPosition;
uniform vec3 lightColour;
uniform vec3 cameraPos;
uniform vec3 ambientColour;
uniform vec3 diffuseColour;
uniform vec3 specularColour;
uniform float shininess;

out vec4 outColour;

void main()
{
    vec3 n = normalize(fragNormal);
    vec3 toLight = normalize(lightPosition - fragPos);
    vec3 toEye = normalize(cameraPos - fragPos);
    vec3 h = normalize(toLight + toEye);
    float lambert = max(dot(n, toLight), 0.0);
    float cosine = max(dot(n, h), 0.0);
    vec3 colour = ambientColour * diffuseColour + lambert * lightColour * diffuseColour;
    if (lambert > 0.0)
        colour += pow(cosine, shininess) * lightColour * specularColour;
    outColour = vec4(colour, 1.0);
}
