#version 330 core
// Bump mapping, the fragment stage (the lab's): the normal comes from a normal map,
// expanded from [0, 1] colours to [-1, 1] by (c - 0.5) * 2, and the surface is lit in
// tangent space, where the unbumped normal is (0, 0, 1). The vertex stage that moves
// the light and eye directions into tangent space is not here: hold or sweep them.
// shaderdbg inspect bump_normal --shader bump_map

in vec2 v_uv;                  // texture coordinate
in vec3 v_light_dir;           // towards the light, in tangent space, not unit length
in vec3 v_eye_dir;             // towards the eye, in tangent space, not unit length
in vec4 v_color;               // the lab's passcolor

uniform sampler2D u_normal_map;
uniform vec3 u_specular_color;
uniform float u_shininess;

out vec4 frag_color;

void main() {
    vec3 bump_texel = texture(u_normal_map, v_uv).rgb;
    vec3 bump_normal = (bump_texel - 0.5) * 2.0;
    vec3 normal = normalize(bump_normal);

    vec3 light_vec = normalize(v_light_dir);
    vec3 eye_vec = normalize(v_eye_dir);
    vec3 half_vec = normalize(light_vec + eye_vec);

    float diffuse = max(dot(light_vec, normal), 0.0);
    float n_dot_h = max(dot(normal, half_vec), 0.0);
    float spec_power = diffuse > 0.0 ? pow(n_dot_h, u_shininess) : 0.0;

    vec3 color = diffuse * v_color.rgb + spec_power * u_specular_color;
    frag_color = vec4(color, v_color.a);
}
