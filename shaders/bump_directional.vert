#version 330 core
// Bump mapping under a directional light, the vertex stage: the handout's world-to-tangent
// matrix M_wt, rows T, B, N (T and N from the mesh in eye space, B = N × T times the
// tangent's handedness), takes the light's direction into tangent space in one product.
// bump_textured.frag lights the textured, normal-mapped surface with it.
// shaderdbg inspect to_tangent --shader bump_directional

in vec3 a_position;
in vec3 a_normal;
in vec4 a_tangent;               // along increasing u; w the handedness (±1)
in vec2 a_uv;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;    // derived from u_view * u_model unless set
uniform vec3 u_light_direction;  // the direction the light travels, in eye space

out vec2 v_uv;
out vec3 v_light_dir;            // towards the light, in tangent space

void main() {
    vec4 eye_position = u_view * (u_model * vec4(a_position, 1.0));
    vec4 clip_position = u_projection * eye_position;

    vec3 normal = normalize(u_normal_matrix * a_normal);
    vec3 tangent = normalize(u_normal_matrix * a_tangent.xyz);
    vec3 bitangent = cross(normal, tangent) * a_tangent.w;
    mat3 to_tangent = transpose(mat3(tangent, bitangent, normal));    // rows T, B, N: M_wt

    vec3 to_light = -u_light_direction;
    v_light_dir = to_tangent * to_light;
    v_uv = a_uv;
    gl_Position = clip_position;
}
