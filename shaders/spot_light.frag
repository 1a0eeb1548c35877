#version 330 core
// A spot light: a point light that shines only inside a cone around its direction.
// Both of the lab's cones side by side: the hard cut-off at spot_arc and the smooth
// roll-off clamp((spot_dot - arc) / (1 - arc), 0, 1); u_smooth picks the one that lights.
// shaderdbg inspect spot_cutoff --shader spot_light

in vec3 v_normal;              // surface normal, not necessarily unit length
in vec3 v_position;            // the shaded point

uniform vec3 u_light_position;
uniform vec3 u_spot_target;    // the point the spot light aims at
uniform float u_spot_arc;      // cosine of the cone's half-angle (the lab: 1.0 - 5.0 / 90.0)
uniform bool u_smooth;         // light with the roll-off instead of the hard cut-off
uniform vec3 u_light_color;
uniform vec3 u_ambient;        // the scene's ambient light
uniform vec3 u_diffuse_color;  // material

out vec4 frag_color;

void main() {
    vec3 normal = normalize(v_normal);
    vec3 light_dir = normalize(u_light_position - v_position);
    float n_dot_l = max(dot(normal, light_dir), 0.0);

    vec3 spot_dir = normalize(u_spot_target - u_light_position);
    vec3 dir_to_surface = normalize(v_position - u_light_position);
    float spot_dot = dot(spot_dir, dir_to_surface);
    float spot_cutoff = spot_dot < u_spot_arc ? 0.0 : 1.0;
    float spot_ramp = (spot_dot - u_spot_arc) / (1.0 - u_spot_arc);
    float spot_rolloff = clamp(spot_ramp, 0.0, 1.0);
    float spot_factor = u_smooth ? spot_rolloff : spot_cutoff;

    vec3 ambient = u_ambient * u_diffuse_color;
    vec3 diffuse = spot_factor * n_dot_l * u_light_color * u_diffuse_color;
    vec3 color = ambient + diffuse;
    frag_color = vec4(color, 1.0);
}
