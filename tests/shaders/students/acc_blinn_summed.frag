#version 330 core
// Blinn-Phong: the colour summed one term at a time

in vec3 fragNormal;
in vec3 fragWorld;

uniform vec3 lampAt;
uniform vec3 lampColour;
uniform vec3 viewerAt;
uniform vec3 ambientTerm;
uniform vec3 baseColour;
uniform vec3 shineColour;
uniform float glossiness;

out vec4 pixel;

void main() {
    vec3 unitN = normalize(fragNormal);
    vec3 toLamp = normalize(lampAt - fragWorld);
    vec3 toViewer = normalize(viewerAt - fragWorld);
    vec3 halfway = normalize(toLamp + toViewer);
    float lambert = max(dot(unitN, toLamp), 0.0);
    float facing = max(dot(unitN, halfway), 0.0);

    vec3 shade = ambientTerm * baseColour;
    shade += lambert * lampColour * baseColour;
    if (lambert > 0.0)
        shade += pow(facing, glossiness) * lampColour * shineColour;

    pixel = vec4(shade, 1.0);
}
