#version 330 core
// Bump mapping, the vertex stage (the lab's): T, B and N are built in eye space from the
// mesh's normal and tangent (handedness in w), and the directions to a point light and to
// the eye are moved into tangent space, where the unbumped normal is (0, 0, 1): component
// by component, LightDir = (L·T, L·B, L·N). bump_map.frag lights with its normal map there.
// shaderdbg inspect v_light_dir --shader bump_point --stage vertex

in vec3 a_position;
in vec3 a_normal;
in vec4 a_tangent;               // along increasing u; w the handedness (±1)
in vec2 a_uv;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;    // derived from u_view * u_model unless set
uniform vec3 u_light_position;   // in eye space
uniform vec4 u_color;            // the lab's passcolor (gl_Color)

out vec2 v_uv;
out vec3 v_light_dir;            // towards the light, in tangent space, not unit length
out vec3 v_eye_dir;              // towards the eye, in tangent space, not unit length
out vec4 v_color;

void main() {
    vec4 world_position = u_model * vec4(a_position, 1.0);
    vec4 eye_position = u_view * world_position;
    vec4 clip_position = u_projection * eye_position;

    vec3 normal = normalize(u_normal_matrix * a_normal);
    vec3 tangent = normalize(u_normal_matrix * a_tangent.xyz);
    vec3 bitangent = cross(normal, tangent) * a_tangent.w;

    vec3 to_light = u_light_position - eye_position.xyz;
    vec3 to_eye = -eye_position.xyz;
    v_light_dir = vec3(dot(to_light, tangent), dot(to_light, bitangent), dot(to_light, normal));
    v_eye_dir = vec3(dot(to_eye, tangent), dot(to_eye, bitangent), dot(to_eye, normal));

    v_uv = a_uv;
    v_color = u_color;
    gl_Position = clip_position;
}
