#version 330 core
// A correct diffuse reading its directional light from a uniform struct.
struct DirLight { vec3 direction; vec3 diffuse; };
in vec3 N_in;
uniform DirLight sun;
uniform vec3 albedo;
out vec4 color;
void main() {
    vec3 n = normalize(N_in);
    vec3 toLight = normalize(-sun.direction);
    float lambert = max(dot(n, toLight), 0.0);
    color = vec4(lambert * sun.diffuse * albedo, 1.0);
}
