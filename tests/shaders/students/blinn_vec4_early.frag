#version 330 core
// A Blinn-Phong student who works in vec4s, returns early where the light is behind, keeps the directions in a
// struct and finds the light direction in a helper.

in vec3 nrm;
in vec3 pos;
uniform vec3 light;
uniform vec3 lightRGB;
uniform vec3 eye;
uniform vec3 ambientRGB;
uniform vec3 matDiffuse;
uniform vec3 matSpecular;
uniform float power;
out vec4 result;

struct Directions {
    vec3 n;
    vec3 v;
    vec3 h;
};

vec3 towards(vec3 to, vec3 from) {
    return normalize(to - from);
}

void main() {
    Directions d;
    d.n = normalize(nrm);
    vec3 L = towards(light, pos);
    d.v = normalize(eye - pos);
    d.h = normalize(L + d.v);
    float NdotL = max(dot(d.n, L), 0.0);
    float NdotH = max(dot(d.n, d.h), 0.0);
    vec4 ambient = vec4(ambientRGB * matDiffuse, 1.0);
    if (NdotL <= 0.0) {
        result = ambient;
        return;
    }
    vec4 diffuse = vec4(NdotL * lightRGB * matDiffuse, 0.0);
    float highlight = pow(NdotH, power);
    vec4 specular = vec4(highlight * lightRGB * matSpecular, 0.0);
    result = ambient + diffuse + specular;
}
