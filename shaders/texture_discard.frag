#version 330 core
// Fragments discarded by a texture: where the mask is dark (below u_threshold) the
// fragment is thrown away and nothing is drawn; elsewhere the surface's texture shows.
// shaderdbg inspect texel --shader texture_discard   (discarded pixels: no value)

in vec2 v_uv;                  // texture coordinate

uniform sampler2D u_texture;
uniform sampler2D u_mask;      // the coverage is in the red channel
uniform float u_threshold;

out vec4 frag_color;

void main() {
    float coverage = texture(u_mask, v_uv).r;
    if (coverage < u_threshold) {
        discard;
    }
    vec4 texel = texture(u_texture, v_uv);
    frag_color = texel;
}
