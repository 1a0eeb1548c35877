#version 330 core
// Paths into values: swizzles of vectors, a field of a struct, an element of
// an array, and an expression evaluated at a line.
struct Material {
    vec3 albedo;
    float rough;
};
uniform Material u_mat;
uniform vec3 u_n;
uniform vec4 u_c;
uniform vec3 u_a;
uniform vec3 u_b;
out vec4 frag_color;

void main() {
    vec3 n = u_n * 2.0;
    vec4 c = u_c + 0.5;
    Material m = u_mat;
    m.rough = m.rough * 4.0;
    float w[3] = float[3](c.x, c.y * 2.0, c.z * 4.0);
    vec3 a = u_a;
    vec3 b = u_b;
    float d = dot(a, b) * 0.5;  // @dot
    frag_color = vec4(n.xy, w[2] + d, m.rough);
}
