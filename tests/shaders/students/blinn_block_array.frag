#version 330 core
// A correct Blinn-Phong reading its varyings from an interface block and its colours and points from one array.
in VS_OUT { vec3 normal; vec3 position; } fs_in;
uniform vec3 u[6];
uniform float shininess;
out vec4 color;
void main() {
    vec3 n = normalize(fs_in.normal);
    vec3 l = normalize(u[0] - fs_in.position);
    vec3 v = normalize(u[2] - fs_in.position);
    vec3 h = normalize(l + v);
    float nl = max(dot(n, l), 0.0);
    float nh = max(dot(n, h), 0.0);
    float sp = nl > 0.0 ? pow(nh, shininess) : 0.0;
    color = vec4(u[3] * u[4] + nl * u[1] * u[4] + sp * u[1] * u[5], 1.0);
}
