#version 330 core
// Macros and #if, as the driver compiles them: shaderdbg inspects the expanded code at these lines.
#define BRIGHTEN(c) c += 0.25
#define TINT tint
#define USE_TINT 1
out vec4 frag_color;
void main() {
    vec3 tint = vec3(0.5, 0.25, 0.125);
    BRIGHTEN(TINT);
#if USE_TINT
    vec3 color = tint;
#else
    vec3 color = vec3(1.0);
#endif
    frag_color = vec4(color, 1.0);
}
