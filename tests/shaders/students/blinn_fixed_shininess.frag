#version 330 core
// a student's Blinn-Phong: the highlight's exponent written as 20, the material's shininess ignored

in vec3 normal_eye;
in vec3 position_eye;

uniform vec3 light_pos;
uniform vec3 light_color;
uniform vec3 eye_pos;
uniform vec3 ambient;
uniform vec3 diffuse_material;
uniform vec3 specular_material;
uniform float shininess;

out vec4 out_color;

void main()
{
    vec3 n = normalize(normal_eye);
    vec3 l = normalize(light_pos - position_eye);
    vec3 v = normalize(eye_pos - position_eye);
    vec3 h = normalize(l + v);
    float diff_term = max(dot(n, l), 0.0);
    float spec_term = max(dot(n, h), 0.0);
    float highlight = 0.0;
    if (diff_term > 0.0)
        highlight = pow(spec_term, 20.0);
    vec3 ambient_part = ambient * diffuse_material;
    vec3 diffuse_part = diff_term * light_color * diffuse_material;
    vec3 specular_part = highlight * light_color * specular_material;
    out_color = vec4(ambient_part + diffuse_part + specular_part, 1.0);
}
