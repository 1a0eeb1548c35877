#version 330 core
// Bump mapping on a textured surface: the colour comes from a colour map and the
// normal from its normal map ((c - 0.5) * 2, in tangent space). The vertex stage that
// moves the light direction into tangent space is not here: hold or sweep it.
// shaderdbg inspect lit --shader bump_textured

in vec2 v_uv;                  // texture coordinate
in vec3 v_light_dir;           // towards the light, in tangent space, not unit length

uniform sampler2D u_color_map;
uniform sampler2D u_normal_map;
uniform vec3 u_ambient;        // the scene's ambient light

out vec4 frag_color;

void main() {
    vec3 albedo = texture(u_color_map, v_uv).rgb;
    vec3 bump_texel = texture(u_normal_map, v_uv).rgb;
    vec3 bump_normal = (bump_texel - 0.5) * 2.0;
    vec3 normal = normalize(bump_normal);

    vec3 light_vec = normalize(v_light_dir);
    float diffuse = max(dot(light_vec, normal), 0.0);

    vec3 ambient = u_ambient * albedo;
    vec3 lit = diffuse * albedo;
    vec3 color = ambient + lit;
    frag_color = vec4(color, 1.0);
}
