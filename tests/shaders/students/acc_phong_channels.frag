#version 330 core
// Phong, with the output's colour and alpha written apart

in vec3 v_normal;
in vec3 v_position;

uniform vec3 u_light_position;
uniform vec3 u_light_color;
uniform vec3 u_eye_position;
uniform vec3 u_ambient;
uniform vec3 u_diffuse_color;
uniform vec3 u_specular_color;
uniform float u_shininess;

out vec4 frag_color;

void main() {
    vec3 n = normalize(v_normal);
    vec3 toL = normalize(u_light_position - v_position);
    vec3 toE = normalize(u_eye_position - v_position);
    vec3 bounce = reflect(-toL, n);

    float cosL = max(dot(n, toL), 0.0);
    float cosR = max(dot(bounce, toE), 0.0);
    float lobe = cosL > 0.0 ? pow(cosR, u_shininess) : 0.0;

    vec3 a = u_ambient * u_diffuse_color;
    vec3 d = cosL * u_light_color * u_diffuse_color;
    vec3 s = lobe * u_light_color * u_specular_color;

    frag_color.rgb = a + d + s;
    frag_color.a = 1.0;
}
