#version 330 core
// Bump mapping without a normal texture: a grid of round bumps worked out from the
// texture coordinate alone (after the procedural bump shader of the OpenGL Shading
// Language book). Off a bump the normal is (0, 0, 1); on one it leans towards the
// bump's edge: (offset, 1) / |(offset, 1)|. Lit in tangent space.
// shaderdbg inspect normal --shader bump_procedural

in vec2 v_uv;                  // texture coordinate
in vec3 v_light_dir;           // towards the light, in tangent space, not unit length

uniform float u_bump_density;  // bumps per unit of texture coordinate
uniform float u_bump_size;     // a bump's squared radius, in cells
uniform vec3 u_surface_color;

out vec4 frag_color;

void main() {
    vec2 cell = u_bump_density * v_uv;
    vec2 offset = fract(cell) - vec2(0.5);     // from the centre of this cell's bump
    float dist2 = dot(offset, offset);
    float lean = inversesqrt(dist2 + 1.0);

    vec2 slope = dist2 < u_bump_size ? offset : vec2(0.0);
    float scale = dist2 < u_bump_size ? lean : 1.0;
    vec3 normal = vec3(slope, 1.0) * scale;

    vec3 light_vec = normalize(v_light_dir);
    float diffuse = max(dot(normal, light_vec), 0.0);
    vec3 color = diffuse * u_surface_color;
    frag_color = vec4(color, 1.0);
}
