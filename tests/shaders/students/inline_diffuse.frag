#version 330 core
// diffuse in one line: no variable for N·L or the diffuse term
in vec3 vNormal;
uniform vec3 lightDir;
uniform vec3 Ld;
uniform vec3 Md;
out vec4 outColor;

void main() {
    vec3 N = normalize(vNormal);
    outColor = vec4(max(dot(N, normalize(-lightDir)), 0.0) * Ld * Md, 1.0);
}
