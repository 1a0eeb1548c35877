#version 330 core
// A Phong student with descriptive names who factors the diffuse colour out of ambient and diffuse.

in vec3 surfaceNormal;
in vec3 surfacePoint;
uniform vec3 lightWorldPos;
uniform vec3 lightColour;
uniform vec3 eyeWorldPos;
uniform vec3 ambientLight;
uniform vec3 materialDiffuse;
uniform vec3 materialSpecular;
uniform float materialShininess;
out vec4 pixelColour;

void main() {
    vec3 unitNormal = normalize(surfaceNormal);
    vec3 towardsLight = normalize(lightWorldPos - surfacePoint);
    vec3 towardsEye = normalize(eyeWorldPos - surfacePoint);
    vec3 mirrored = reflect(-towardsLight, unitNormal);
    float lambertTerm = max(dot(unitNormal, towardsLight), 0.0);
    float mirrorTerm = max(dot(mirrored, towardsEye), 0.0);
    float highlight = lambertTerm > 0.0 ? pow(mirrorTerm, materialShininess) : 0.0;
    vec3 specularTerm = highlight * lightColour * materialSpecular;
    vec3 total = materialDiffuse * (ambientLight + lambertTerm * lightColour) + specularTerm;
    pixelColour = vec4(total, 1.0);
}
