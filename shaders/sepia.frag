#version 330 core
// Sepia: the NTSC gray tinted by (1.2, 1.0, 0.8). Bright texels give a red channel
// above 1: a float target keeps it, an 8-bit window would clamp it.
// shaderdbg inspect sepia --shader sepia

in vec2 v_uv;                  // texture coordinate

uniform sampler2D u_texture;

out vec4 frag_color;

void main() {
    vec4 texel = texture(u_texture, v_uv);
    float gray = dot(texel.rgb, vec3(0.299, 0.587, 0.114));
    vec3 sepia = gray * vec3(1.2, 1.0, 0.8);
    frag_color = vec4(sepia, 1.0);
}
