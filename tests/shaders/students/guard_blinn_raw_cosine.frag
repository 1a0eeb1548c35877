#version 330 core
// a student's Blinn-Phong, right: the cosine is left unclamped, and the shader stops with the ambient
// light wherever it is not positive, so no later line ever reads a negative one
in vec3 fragNormal;
in vec3 fragPos;

uniform vec3 lampPos;
uniform vec3 lampColour;
uniform vec3 cameraPos;
uniform vec3 ambientLight;
uniform vec3 matDiffuse;
uniform vec3 matSpecular;
uniform float gloss;

out vec4 pixel;

void main()
{
    vec3 nrm = normalize(fragNormal);
    vec3 toLamp = normalize(lampPos - fragPos);
    vec3 toCamera = normalize(cameraPos - fragPos);
    vec3 ambientPart = ambientLight * matDiffuse;

    float nDotL = dot(nrm, toLamp);
    if (nDotL <= 0.0) {
        pixel = vec4(ambientPart, 1.0);
        return;
    }

    vec3 halfway = normalize(toLamp + toCamera);
    float highlight = pow(max(dot(nrm, halfway), 0.0), gloss);
    vec3 lit = ambientPart + nDotL * lampColour * matDiffuse + highlight * lampColour * matSpecular;
    pixel = vec4(lit, 1.0);
}
