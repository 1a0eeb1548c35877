#version 330 core
// shaderdbg stability: one float per pixel column, made from a 32-bit pattern with no
// arithmetic on it, so each value regime reaches the capture exactly as it is.
uniform uint u_bits[16];
out vec4 frag_color;

void main() {
    float value = uintBitsToFloat(u_bits[int(gl_FragCoord.x)]);
    frag_color = vec4(value);
}
