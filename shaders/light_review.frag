#version 330 core
// The lab's "light source review", per fragment: colour = emission + global ambient +
// the sum over the lights of attenuation · spotlight · (ambient + diffuse + specular).
// A light with position.w = 0 is directional (xyz points towards it, no attenuation);
// one with spot_arc <= -1 shines everywhere, others roll off at the edge of their cone.
// Steps inside the loop run once per light: shaderdbg inspect attenuation --hit 2

struct Light {
    vec4 position;         // w = 1: a point at xyz; w = 0: a direction towards the light
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    vec3 spot_direction;   // where a spot light points
    float spot_arc;        // cosine of the cone's half-angle; <= -1: not a spot light
    vec3 attenuation;      // k_c, k_l, k_q
};

const int LIGHTS = 3;

in vec3 v_normal;              // surface normal, not necessarily unit length
in vec3 v_position;            // the shaded point

uniform Light u_lights[LIGHTS];
uniform vec3 u_eye_position;
uniform vec3 u_global_ambient;
uniform vec3 u_emission;       // material
uniform vec3 u_ambient_color;  // material
uniform vec3 u_diffuse_color;  // material
uniform vec3 u_specular_color; // material
uniform float u_shininess;

out vec4 frag_color;

void main() {
    vec3 normal = normalize(v_normal);
    vec3 view_dir = normalize(u_eye_position - v_position);
    vec3 global_term = u_global_ambient * u_ambient_color;
    vec3 total = u_emission + global_term;

    for (int i = 0; i < LIGHTS; ++i) {
        vec3 to_light = u_lights[i].position.xyz - v_position * u_lights[i].position.w;
        float light_distance = length(to_light);
        vec3 light_dir = to_light / light_distance;
        vec3 k = u_lights[i].attenuation;
        float falloff = k.x + k.y * light_distance + k.z * light_distance * light_distance;
        float attenuation = u_lights[i].position.w == 0.0 ? 1.0 : 1.0 / falloff;

        vec3 spot_axis = normalize(u_lights[i].spot_direction);
        float spot_dot = dot(-light_dir, spot_axis);
        float arc = u_lights[i].spot_arc;
        float spot_ramp = (spot_dot - arc) / (1.0 - arc);
        float spotlight = arc <= -1.0 ? 1.0 : clamp(spot_ramp, 0.0, 1.0);

        vec3 half_vector = normalize(light_dir + view_dir);
        float n_dot_l = max(dot(normal, light_dir), 0.0);
        float n_dot_h = max(dot(normal, half_vector), 0.0);
        float spec_power = n_dot_l > 0.0 ? pow(n_dot_h, u_shininess) : 0.0;

        vec3 ambient = u_lights[i].ambient * u_ambient_color;
        vec3 diffuse = n_dot_l * u_lights[i].diffuse * u_diffuse_color;
        vec3 specular = spec_power * u_lights[i].specular * u_specular_color;
        vec3 contribution = attenuation * spotlight * (ambient + diffuse + specular);
        total += contribution;
    }
    frag_color = vec4(total, 1.0);
}
