#version 330 core
// Black and white: a texel's brightness by the NTSC weights (0.299, 0.587, 0.114),
// shown in every channel.
// shaderdbg inspect gray --shader grayscale

in vec2 v_uv;                  // texture coordinate

uniform sampler2D u_texture;

out vec4 frag_color;

void main() {
    vec4 texel = texture(u_texture, v_uv);
    float gray = dot(texel.rgb, vec3(0.299, 0.587, 0.114));
    vec3 color = vec3(gray);
    frag_color = vec4(color, texel.a);
}
