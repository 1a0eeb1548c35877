#version 330 core
// Bump mapping under a spot light, the fragment stage: the normal from the normal map
// ((c - 0.5) * 2), lit by a light whose direction and axis arrive in tangent space from
// bump_spot.vert, faded towards the cone's edge by the lab's smooth roll-off
// clamp((spot_dot - arc) / (1 - arc), 0, 1).
// shaderdbg inspect spot_factor --shader bump_spot

in vec2 v_uv;                  // texture coordinate
in vec3 v_light_dir;           // towards the light, in tangent space, not unit length
in vec3 v_spot_dir;            // the spot's axis, in tangent space, not unit length

uniform sampler2D u_normal_map;
uniform float u_spot_arc;      // cos of the cone's half-angle
uniform vec3 u_surface_color;

out vec4 frag_color;

void main() {
    vec3 bump_texel = texture(u_normal_map, v_uv).rgb;
    vec3 bump_normal = (bump_texel - 0.5) * 2.0;
    vec3 normal = normalize(bump_normal);

    vec3 light_vec = normalize(v_light_dir);
    vec3 spot_axis = normalize(v_spot_dir);
    float spot_dot = dot(-light_vec, spot_axis);
    float spot_factor = clamp((spot_dot - u_spot_arc) / (1.0 - u_spot_arc), 0.0, 1.0);

    float diffuse = max(dot(light_vec, normal), 0.0) * spot_factor;
    vec3 color = diffuse * u_surface_color;
    frag_color = vec4(color, 1.0);
}
