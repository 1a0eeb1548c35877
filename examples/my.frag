#version 330 core
// A small shader of your own, for the README's examples: a Lambert term from a swept
// normal, a square root of a swept input (undefined below 0), and a matrix uniform.
in vec3 v_normal;
in float t;
uniform vec3 u_light_dir;
uniform mat3 u_m;
out vec4 frag_color;

void main() {
    vec3 n = normalize(v_normal);
    float n_dot_l = max(dot(n, normalize(u_light_dir + vec3(0.0, 0.0, 1.0))), 0.0);
    float root = sqrt(t);
    vec3 turned = u_m * n;
    frag_color = vec4(turned * n_dot_l, root);
}
