#version 330 core
// Bump mapping from a height map: the normal is worked out from the slope of the
// height texture (central differences, one texel either side), so no normal map is
// needed. Lit in tangent space.
// shaderdbg inspect slope --shader bump_height

in vec2 v_uv;                  // texture coordinate
in vec3 v_light_dir;           // towards the light, in tangent space, not unit length

uniform sampler2D u_height_map;  // the height is in the red channel
uniform float u_bump_scale;      // how steep a height step of 1 is
uniform vec3 u_surface_color;

out vec4 frag_color;

void main() {
    vec2 texel_size = 1.0 / vec2(textureSize(u_height_map, 0));
    float height_left = texture(u_height_map, v_uv - vec2(texel_size.x, 0.0)).r;
    float height_right = texture(u_height_map, v_uv + vec2(texel_size.x, 0.0)).r;
    float height_down = texture(u_height_map, v_uv - vec2(0.0, texel_size.y)).r;
    float height_up = texture(u_height_map, v_uv + vec2(0.0, texel_size.y)).r;

    vec2 slope = vec2(height_right - height_left, height_up - height_down) * u_bump_scale;
    vec3 normal = normalize(vec3(-slope, 1.0));

    vec3 light_vec = normalize(v_light_dir);
    float diffuse = max(dot(normal, light_vec), 0.0);
    vec3 color = diffuse * u_surface_color;
    frag_color = vec4(color, 1.0);
}
