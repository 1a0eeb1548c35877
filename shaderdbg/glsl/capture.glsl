// shaderdbg capture runtime, placed before the user's declarations.
// Every captured value is kept as raw 32-bit patterns plus a type code, so the
// chosen encoding (encode_*.glsl) decides how it leaves the shader.
// Type codes are 1 + the index in shaderdbg.decode.GLSL_TYPES.

#ifdef SDBG_VERTEX
flat out uvec4 _sdbg_meta;                    // per vertex, read back by transform feedback
#else
layout(location = 0) out uvec4 _sdbg_meta;   // (state, type code, hits, captured)
#endif

uniform uint _sdbg_hit;                       // which hit of the probe to keep; 0 = the last

uint _sdbg_c[16];                             // components, column-major for matrices
uint _sdbg_type = 0u;
uint _sdbg_hits = 0u;
bool _sdbg_captured = false;
bool _sdbg_discarded = false;

// Called each time the probe's site runs; says whether to capture this time.
bool _sdbg_take() {
    if (_sdbg_discarded) return false;
    _sdbg_hits += 1u;
    return _sdbg_hit == 0u || _sdbg_hits == _sdbg_hit;
}

// Replaces `discard`: the fragment is reported as discarded, nothing after it is recorded.
void _sdbg_discard() { _sdbg_discarded = true; }

void _sdbg_store(uint type_code, int first, uvec4 bits) {
    _sdbg_type = type_code;
    _sdbg_captured = true;
    _sdbg_c[first] = bits.x; _sdbg_c[first + 1] = bits.y;
    _sdbg_c[first + 2] = bits.z; _sdbg_c[first + 3] = bits.w;
}

uvec4 _sdbg_f(vec4 v) { return floatBitsToUint(v); }
uvec4 _sdbg_i(ivec4 v) { return uvec4(v); }
uvec4 _sdbg_b(bvec4 v) { return uvec4(v); }

void _sdbg_capture(float v) { _sdbg_store(1u, 0, _sdbg_f(vec4(v, 0.0, 0.0, 0.0))); }
void _sdbg_capture(vec2 v)  { _sdbg_store(2u, 0, _sdbg_f(vec4(v, 0.0, 0.0))); }
void _sdbg_capture(vec3 v)  { _sdbg_store(3u, 0, _sdbg_f(vec4(v, 0.0))); }
void _sdbg_capture(vec4 v)  { _sdbg_store(4u, 0, _sdbg_f(v)); }
void _sdbg_capture(int v)   { _sdbg_store(5u, 0, _sdbg_i(ivec4(v, 0, 0, 0))); }
void _sdbg_capture(ivec2 v) { _sdbg_store(6u, 0, _sdbg_i(ivec4(v, 0, 0))); }
void _sdbg_capture(ivec3 v) { _sdbg_store(7u, 0, _sdbg_i(ivec4(v, 0))); }
void _sdbg_capture(ivec4 v) { _sdbg_store(8u, 0, _sdbg_i(v)); }
void _sdbg_capture(uint v)  { _sdbg_store(9u, 0, uvec4(v, 0u, 0u, 0u)); }
void _sdbg_capture(uvec2 v) { _sdbg_store(10u, 0, uvec4(v, 0u, 0u)); }
void _sdbg_capture(uvec3 v) { _sdbg_store(11u, 0, uvec4(v, 0u)); }
void _sdbg_capture(uvec4 v) { _sdbg_store(12u, 0, v); }
void _sdbg_capture(bool v)  { _sdbg_store(13u, 0, _sdbg_b(bvec4(v, false, false, false))); }
void _sdbg_capture(bvec2 v) { _sdbg_store(14u, 0, _sdbg_b(bvec4(v, false, false))); }
void _sdbg_capture(bvec3 v) { _sdbg_store(15u, 0, _sdbg_b(bvec4(v, false))); }
void _sdbg_capture(bvec4 v) { _sdbg_store(16u, 0, _sdbg_b(v)); }

// Matrices: columns one after another (GLSL's column-major order), packed tight.
void _sdbg_column(uint t, int first, vec2 c) {
    _sdbg_store(t, first, uvec4(_sdbg_f(vec4(c, 0.0, 0.0)).xy, _sdbg_c[first + 2], _sdbg_c[first + 3]));
}
void _sdbg_column(uint t, int first, vec3 c) {
    _sdbg_store(t, first, uvec4(_sdbg_f(vec4(c, 0.0)).xyz, _sdbg_c[first + 3]));
}
void _sdbg_column(uint t, int first, vec4 c) { _sdbg_store(t, first, _sdbg_f(c)); }

void _sdbg_capture(mat2 m)   { for (int i = 0; i < 2; i++) _sdbg_column(17u, 2 * i, m[i]); }
void _sdbg_capture(mat2x3 m) { for (int i = 0; i < 2; i++) _sdbg_column(18u, 3 * i, m[i]); }
void _sdbg_capture(mat2x4 m) { for (int i = 0; i < 2; i++) _sdbg_column(19u, 4 * i, m[i]); }
void _sdbg_capture(mat3x2 m) { for (int i = 0; i < 3; i++) _sdbg_column(20u, 2 * i, m[i]); }
void _sdbg_capture(mat3 m)   { for (int i = 0; i < 3; i++) _sdbg_column(21u, 3 * i, m[i]); }
void _sdbg_capture(mat3x4 m) { for (int i = 0; i < 3; i++) _sdbg_column(22u, 4 * i, m[i]); }
void _sdbg_capture(mat4x2 m) { for (int i = 0; i < 4; i++) _sdbg_column(23u, 2 * i, m[i]); }
void _sdbg_capture(mat4x3 m) { for (int i = 0; i < 4; i++) _sdbg_column(24u, 3 * i, m[i]); }
void _sdbg_capture(mat4 m)   { for (int i = 0; i < 4; i++) _sdbg_column(25u, 4 * i, m[i]); }

// 0 float, 1 int, 2 uint, 3 bool: how the raw patterns are to be read.
uint _sdbg_kind() {
    if (_sdbg_type >= 5u && _sdbg_type <= 8u) return 1u;
    if (_sdbg_type >= 9u && _sdbg_type <= 12u) return 2u;
    if (_sdbg_type >= 13u && _sdbg_type <= 16u) return 3u;
    return 0u;
}

uvec4 _sdbg_slot(int i) { return uvec4(_sdbg_c[4 * i], _sdbg_c[4 * i + 1], _sdbg_c[4 * i + 2], _sdbg_c[4 * i + 3]); }

void _sdbg_begin() {
    for (int i = 0; i < 16; i++) _sdbg_c[i] = 0u;
}

void _sdbg_emit();   // defined by the encoding

// state: 0 ok, 1 discarded, 2 unreached (shaderdbg.decode.State)
void _sdbg_end() {
    uint state = _sdbg_discarded ? 1u : (_sdbg_captured ? 0u : 2u);
    _sdbg_meta = uvec4(state, _sdbg_type, _sdbg_hits, _sdbg_captured ? 1u : 0u);
    _sdbg_emit();
}

// The capture as an expression, for an assignment inside an expression (keep.glsl).
#define SDBG_CAP(T) int _sdbg_cap(T v) { if (_sdbg_take()) _sdbg_capture(v); return 0; }
SDBG_EACH_TYPE(SDBG_CAP)
