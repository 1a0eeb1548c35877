// shaderdbg: an assignment inside an expression, captured where it runs.
// `_sdbg_keep(y = 5.0, <capture of y>)` evaluates the assignment, then the capture (a call's
// arguments are evaluated once each, left to right: GLSL 4.60 section 6.1.1), and gives the
// assignment's value back unchanged; the capture is an int-valued call (0) of the runtime's.
#define SDBG_EACH_TYPE(F) F(float) F(vec2) F(vec3) F(vec4) F(int) F(ivec2) F(ivec3) F(ivec4) \
    F(uint) F(uvec2) F(uvec3) F(uvec4) F(bool) F(bvec2) F(bvec3) F(bvec4) \
    F(mat2) F(mat2x3) F(mat2x4) F(mat3x2) F(mat3) F(mat3x4) F(mat4x2) F(mat4x3) F(mat4)
#define SDBG_KEEP(T) T _sdbg_keep(T v, int done) { return v; }
SDBG_EACH_TYPE(SDBG_KEEP)
