#version 330 core
// diffuse in one line, N·L not clamped: light from behind subtracts
in vec3 vNormal;
uniform vec3 lightDir;
uniform vec3 Ld;
uniform vec3 Md;
out vec4 outColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(-lightDir);
    outColor = vec4(dot(N, L) * Ld * Md, 1.0);
}
