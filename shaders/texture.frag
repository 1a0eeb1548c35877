#version 330 core
// Plain texturing: the texel at the fragment's texture coordinate is its colour.
// shaderdbg inspect texel --shader texture

in vec2 v_uv;                  // texture coordinate (the lab's gl_TexCoord[0].st)

uniform sampler2D u_texture;

out vec4 frag_color;

void main() {
    vec4 texel = texture(u_texture, v_uv);
    frag_color = texel;
}
