#version 330 core
// A diffuse student who copies each vector first and normalizes it in place.

in vec3 vNormal;
uniform vec3 lightDir;
uniform vec3 lightColor;
uniform vec3 albedo;
out vec4 outColor;

void main() {
    vec3 n = vNormal;
    n = normalize(n);
    vec3 l = -lightDir;
    l *= inversesqrt(dot(l, l));
    float lambert = max(dot(n, l), 0.0);
    outColor = vec4(lambert * lightColor * albedo, 1.0);
}
