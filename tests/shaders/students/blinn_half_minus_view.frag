#version 330 core
// a student's Blinn-Phong: own names, a helper function, the half vector from L − V (one slip, line 27)

in vec3 vNormal;
in vec3 vPos;

uniform vec3 lightPos;
uniform vec3 lightColor;
uniform vec3 eyePos;
uniform vec3 ambient;
uniform vec3 Kd;
uniform vec3 Ks;
uniform float shininess;

out vec4 FragColor;

float specularTerm(vec3 n, vec3 h, float lambert)
{
    return lambert > 0.0 ? pow(max(dot(n, h), 0.0), shininess) : 0.0;
}

void main()
{
    vec3 N = normalize(vNormal);
    vec3 L = normalize(lightPos - vPos);
    vec3 V = normalize(eyePos - vPos);
    vec3 H = normalize(L - V);
    float NdotL = max(dot(N, L), 0.0);
    float NdotH = max(dot(N, H), 0.0);
    vec3 amb = ambient * Kd;
    vec3 diff = NdotL * lightColor * Kd;
    float sp = specularTerm(N, H, NdotL);
    vec3 spec = sp * lightColor * Ks;
    vec3 total = amb + diff + spec;
    FragColor = vec4(total, 1.0);
}
