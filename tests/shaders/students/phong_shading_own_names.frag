#version 330 core
// a student's Phong shading, the fragment stage: the Phong reflection model per fragment

in vec3 fragPos;
in vec3 fragNormal;

uniform vec3 lightPosition;
uniform vec3 lightColour;
uniform vec3 cameraPos;
uniform vec3 ambientColour;
uniform vec3 matDiffuse;
uniform vec3 matSpecular;
uniform float specExponent;

out vec4 colourOut;

float phongSpecular(vec3 R, vec3 V, float NdotL)
{
    float RdotV = max(dot(R, V), 0.0);
    return NdotL > 0.0 ? pow(RdotV, specExponent) : 0.0;
}

void main()
{
    vec3 N = normalize(fragNormal);
    vec3 L = normalize(lightPosition - fragPos);
    vec3 V = normalize(cameraPos - fragPos);
    vec3 R = reflect(-L, N);
    float NdotL = max(dot(N, L), 0.0);
    vec3 ambient = ambientColour * matDiffuse;
    vec3 diffuse = NdotL * lightColour * matDiffuse;
    float s = phongSpecular(R, V, NdotL);
    vec3 specular = s * lightColour * matSpecular;
    colourOut = vec4(ambient + diffuse + specular, 1.0);
}
