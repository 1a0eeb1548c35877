#version 330 core
// a student's diffuse with names that say nothing: which of a and b is the light's colour?
in vec3 nrm;
uniform vec3 dir;
uniform vec3 a;
uniform vec3 b;
out vec4 color;

void main() {
    vec3 n = normalize(nrm);
    float lambert = max(dot(n, normalize(-dir)), 0.0);
    color = vec4(lambert * a * b, 1.0);
}
