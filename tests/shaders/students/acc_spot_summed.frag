#version 330 core
// a spot light, its colour summed from the ambient up

in vec3 v_normal;
in vec3 v_position;

uniform vec3 u_light_position;
uniform vec3 u_spot_target;
uniform float u_spot_arc;
uniform bool u_smooth;
uniform vec3 u_light_color;
uniform vec3 u_ambient;
uniform vec3 u_diffuse_color;

out vec4 frag_color;

void main() {
    vec3 nrm = normalize(v_normal);
    vec3 toBulb = normalize(u_light_position - v_position);
    float lit = max(dot(nrm, toBulb), 0.0);

    vec3 beam = normalize(u_spot_target - u_light_position);
    float along = dot(beam, -toBulb);
    float inside = along < u_spot_arc ? 0.0 : 1.0;
    float ramp = clamp((along - u_spot_arc) / (1.0 - u_spot_arc), 0.0, 1.0);
    float cone = u_smooth ? ramp : inside;

    vec3 total = u_ambient * u_diffuse_color;
    total += cone * lit * u_light_color * u_diffuse_color;
    frag_color = vec4(total, 1.0);
}
