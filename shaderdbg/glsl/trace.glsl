// shaderdbg trace runtime, placed before the user's declarations.
// Every statement the fragment runs appends one record to its pixel's log: a head word
// (site * 32 + type code, the codes of capture.glsl; 0: a mark without a value) and then
// the value's components as raw 32-bit patterns, matrices column by column. A pixel's
// log starts with three header words: the words kept, the words the whole run needed, and
// the records lost to the capacity (bit 31: the fragment was discarded). The log leaves by
// a storage buffer where there is one (SDBG_TRACE_STORAGE; in a vertex shader, SDBG_VERTEX,
// a region per vertex), else through the 8 colour targets, 32 words a draw (the header,
// then 29 words of the log from _sdbg_window * 29). SDBG_EARLY_TESTS: on a mesh, the depth
// test runs before the shader, so a pixel's log is the fragment the framebuffer keeps.

#ifdef SDBG_EARLY_TESTS
layout(early_fragment_tests) in;
#endif
#ifdef SDBG_TRACE_STORAGE
layout(std430, binding = 0) buffer _sdbg_trace_log { uint _sdbg_log[]; };
uniform ivec4 _sdbg_rect;        // the traced pixels: x0, y0, width, height
#else
layout(location = 0) out uvec4 _sdbg_w0;
layout(location = 1) out uvec4 _sdbg_w1;
layout(location = 2) out uvec4 _sdbg_w2;
layout(location = 3) out uvec4 _sdbg_w3;
layout(location = 4) out uvec4 _sdbg_w4;
layout(location = 5) out uvec4 _sdbg_w5;
layout(location = 6) out uvec4 _sdbg_w6;
layout(location = 7) out uvec4 _sdbg_w7;
uniform uint _sdbg_window;       // which 29 words of the log this draw writes
uint _sdbg_win[32];
#endif
uniform uint _sdbg_capacity;     // words per pixel, the three header words included

uint _sdbg_base = 0u;            // this pixel's first word in the storage buffer
uint _sdbg_used = 0u;            // words of the log kept so far
uint _sdbg_needed = 0u;          // words the run has needed so far (kept or not)
uint _sdbg_lost = 0u;            // records that did not fit
bool _sdbg_on = false;           // this fragment is traced
bool _sdbg_discarded = false;

// Replaces `discard`: the fragment is reported as discarded, nothing after it is recorded.
void _sdbg_discard() { _sdbg_discarded = true; }

void _sdbg_word(uint w) {
#ifdef SDBG_TRACE_STORAGE
    _sdbg_log[_sdbg_base + 3u + _sdbg_used] = w;
#else
    // constant indices only: softpipe loses stores through a computed index where a quad diverges
    uint slot = _sdbg_used - _sdbg_window * 29u;       // wraps past the window's end
    for (int j = 0; j < 29; j++) {
        if (slot == uint(j)) _sdbg_win[3 + j] = w;
    }
#endif
    _sdbg_used += 1u;
}

void _sdbg_words(uvec4 w, uint n) { for (uint i = 0u; i < n; i++) _sdbg_word(w[i]); }

// Starts a record of n components; false (the record counted as lost) once the log is full:
// the log kept is always a prefix of the run.
bool _sdbg_head(uint site, uint code, uint n) {
    if (!_sdbg_on || _sdbg_discarded) return false;
    _sdbg_needed += 1u + n;
    if (_sdbg_lost > 0u || 3u + _sdbg_used + 1u + n > _sdbg_capacity) {
        _sdbg_lost += 1u;
        return false;
    }
    _sdbg_word(site * 32u + code);
    return true;
}

void _sdbg_mark(uint site) { _sdbg_head(site, 0u, 0u); }

// One overload per capturable type (type code = 1 + its index in shaderdbg.types.GLSL_TYPES).
void _sdbg_rec(uint site, float v) { if (_sdbg_head(site, 1u, 1u)) _sdbg_words(floatBitsToUint(vec4(v, 0.0, 0.0, 0.0)), 1u); }
void _sdbg_rec(uint site, vec2 v) { if (_sdbg_head(site, 2u, 2u)) _sdbg_words(floatBitsToUint(vec4(v, 0.0, 0.0)), 2u); }
void _sdbg_rec(uint site, vec3 v) { if (_sdbg_head(site, 3u, 3u)) _sdbg_words(floatBitsToUint(vec4(v, 0.0)), 3u); }
void _sdbg_rec(uint site, vec4 v) { if (_sdbg_head(site, 4u, 4u)) _sdbg_words(floatBitsToUint(v), 4u); }
void _sdbg_rec(uint site, int v) { if (_sdbg_head(site, 5u, 1u)) _sdbg_words(uvec4(ivec4(v, 0, 0, 0)), 1u); }
void _sdbg_rec(uint site, ivec2 v) { if (_sdbg_head(site, 6u, 2u)) _sdbg_words(uvec4(ivec4(v, 0, 0)), 2u); }
void _sdbg_rec(uint site, ivec3 v) { if (_sdbg_head(site, 7u, 3u)) _sdbg_words(uvec4(ivec4(v, 0)), 3u); }
void _sdbg_rec(uint site, ivec4 v) { if (_sdbg_head(site, 8u, 4u)) _sdbg_words(uvec4(v), 4u); }
void _sdbg_rec(uint site, uint v) { if (_sdbg_head(site, 9u, 1u)) _sdbg_words(uvec4(v, 0u, 0u, 0u), 1u); }
void _sdbg_rec(uint site, uvec2 v) { if (_sdbg_head(site, 10u, 2u)) _sdbg_words(uvec4(v, 0u, 0u), 2u); }
void _sdbg_rec(uint site, uvec3 v) { if (_sdbg_head(site, 11u, 3u)) _sdbg_words(uvec4(v, 0u), 3u); }
void _sdbg_rec(uint site, uvec4 v) { if (_sdbg_head(site, 12u, 4u)) _sdbg_words(v, 4u); }
void _sdbg_rec(uint site, bool v) { if (_sdbg_head(site, 13u, 1u)) _sdbg_words(uvec4(bvec4(v, false, false, false)), 1u); }
void _sdbg_rec(uint site, bvec2 v) { if (_sdbg_head(site, 14u, 2u)) _sdbg_words(uvec4(bvec4(v, false, false)), 2u); }
void _sdbg_rec(uint site, bvec3 v) { if (_sdbg_head(site, 15u, 3u)) _sdbg_words(uvec4(bvec4(v, false)), 3u); }
void _sdbg_rec(uint site, bvec4 v) { if (_sdbg_head(site, 16u, 4u)) _sdbg_words(uvec4(v), 4u); }
void _sdbg_rec(uint site, mat2 v) { if (_sdbg_head(site, 17u, 4u)) for (int i = 0; i < 2; i++) _sdbg_words(floatBitsToUint(vec4(v[i], 0.0, 0.0)), 2u); }
void _sdbg_rec(uint site, mat2x3 v) { if (_sdbg_head(site, 18u, 6u)) for (int i = 0; i < 2; i++) _sdbg_words(floatBitsToUint(vec4(v[i], 0.0)), 3u); }
void _sdbg_rec(uint site, mat2x4 v) { if (_sdbg_head(site, 19u, 8u)) for (int i = 0; i < 2; i++) _sdbg_words(floatBitsToUint(v[i]), 4u); }
void _sdbg_rec(uint site, mat3x2 v) { if (_sdbg_head(site, 20u, 6u)) for (int i = 0; i < 3; i++) _sdbg_words(floatBitsToUint(vec4(v[i], 0.0, 0.0)), 2u); }
void _sdbg_rec(uint site, mat3 v) { if (_sdbg_head(site, 21u, 9u)) for (int i = 0; i < 3; i++) _sdbg_words(floatBitsToUint(vec4(v[i], 0.0)), 3u); }
void _sdbg_rec(uint site, mat3x4 v) { if (_sdbg_head(site, 22u, 12u)) for (int i = 0; i < 3; i++) _sdbg_words(floatBitsToUint(v[i]), 4u); }
void _sdbg_rec(uint site, mat4x2 v) { if (_sdbg_head(site, 23u, 8u)) for (int i = 0; i < 4; i++) _sdbg_words(floatBitsToUint(vec4(v[i], 0.0, 0.0)), 2u); }
void _sdbg_rec(uint site, mat4x3 v) { if (_sdbg_head(site, 24u, 12u)) for (int i = 0; i < 4; i++) _sdbg_words(floatBitsToUint(vec4(v[i], 0.0)), 3u); }
void _sdbg_rec(uint site, mat4 v) { if (_sdbg_head(site, 25u, 16u)) for (int i = 0; i < 4; i++) _sdbg_words(floatBitsToUint(v[i]), 4u); }

// The value passes through, recorded: conditions, switch selectors, returned values.
float _sdbg_pass(uint site, float v) { _sdbg_rec(site, v); return v; }
vec2 _sdbg_pass(uint site, vec2 v) { _sdbg_rec(site, v); return v; }
vec3 _sdbg_pass(uint site, vec3 v) { _sdbg_rec(site, v); return v; }
vec4 _sdbg_pass(uint site, vec4 v) { _sdbg_rec(site, v); return v; }
int _sdbg_pass(uint site, int v) { _sdbg_rec(site, v); return v; }
ivec2 _sdbg_pass(uint site, ivec2 v) { _sdbg_rec(site, v); return v; }
ivec3 _sdbg_pass(uint site, ivec3 v) { _sdbg_rec(site, v); return v; }
ivec4 _sdbg_pass(uint site, ivec4 v) { _sdbg_rec(site, v); return v; }
uint _sdbg_pass(uint site, uint v) { _sdbg_rec(site, v); return v; }
uvec2 _sdbg_pass(uint site, uvec2 v) { _sdbg_rec(site, v); return v; }
uvec3 _sdbg_pass(uint site, uvec3 v) { _sdbg_rec(site, v); return v; }
uvec4 _sdbg_pass(uint site, uvec4 v) { _sdbg_rec(site, v); return v; }
bool _sdbg_pass(uint site, bool v) { _sdbg_rec(site, v); return v; }
bvec2 _sdbg_pass(uint site, bvec2 v) { _sdbg_rec(site, v); return v; }
bvec3 _sdbg_pass(uint site, bvec3 v) { _sdbg_rec(site, v); return v; }
bvec4 _sdbg_pass(uint site, bvec4 v) { _sdbg_rec(site, v); return v; }
mat2 _sdbg_pass(uint site, mat2 v) { _sdbg_rec(site, v); return v; }
mat2x3 _sdbg_pass(uint site, mat2x3 v) { _sdbg_rec(site, v); return v; }
mat2x4 _sdbg_pass(uint site, mat2x4 v) { _sdbg_rec(site, v); return v; }
mat3x2 _sdbg_pass(uint site, mat3x2 v) { _sdbg_rec(site, v); return v; }
mat3 _sdbg_pass(uint site, mat3 v) { _sdbg_rec(site, v); return v; }
mat3x4 _sdbg_pass(uint site, mat3x4 v) { _sdbg_rec(site, v); return v; }
mat4x2 _sdbg_pass(uint site, mat4x2 v) { _sdbg_rec(site, v); return v; }
mat4x3 _sdbg_pass(uint site, mat4x3 v) { _sdbg_rec(site, v); return v; }
mat4 _sdbg_pass(uint site, mat4 v) { _sdbg_rec(site, v); return v; }

void _sdbg_trace_begin() {
#if defined(SDBG_TRACE_STORAGE) && defined(SDBG_VERTEX)
    int v = gl_VertexID - _sdbg_rect.x;               // the traced vertices: first, count in z
    _sdbg_on = v >= 0 && v < _sdbg_rect.z;
    _sdbg_base = uint(max(v, 0)) * _sdbg_capacity;
#elif defined(SDBG_TRACE_STORAGE)
    ivec2 p = SDBG_PIXEL - _sdbg_rect.xy;
    _sdbg_on = all(greaterThanEqual(p, ivec2(0))) && all(lessThan(p, _sdbg_rect.zw));
    _sdbg_base = uint(p.y * _sdbg_rect.z + p.x) * _sdbg_capacity;
#else
    _sdbg_on = true;
    for (int i = 0; i < 32; i++) _sdbg_win[i] = 0u;
#endif
}

void _sdbg_trace_end() {
    uint flags = _sdbg_lost | (_sdbg_discarded ? 0x80000000u : 0u);
#ifdef SDBG_TRACE_STORAGE
    if (_sdbg_on) {
        _sdbg_log[_sdbg_base] = _sdbg_used;
        _sdbg_log[_sdbg_base + 1u] = _sdbg_needed;
        _sdbg_log[_sdbg_base + 2u] = flags;
    }
#else
    _sdbg_win[0] = _sdbg_used;
    _sdbg_win[1] = _sdbg_needed;
    _sdbg_win[2] = flags;
    _sdbg_w0 = uvec4(_sdbg_win[0], _sdbg_win[1], _sdbg_win[2], _sdbg_win[3]);
    _sdbg_w1 = uvec4(_sdbg_win[4], _sdbg_win[5], _sdbg_win[6], _sdbg_win[7]);
    _sdbg_w2 = uvec4(_sdbg_win[8], _sdbg_win[9], _sdbg_win[10], _sdbg_win[11]);
    _sdbg_w3 = uvec4(_sdbg_win[12], _sdbg_win[13], _sdbg_win[14], _sdbg_win[15]);
    _sdbg_w4 = uvec4(_sdbg_win[16], _sdbg_win[17], _sdbg_win[18], _sdbg_win[19]);
    _sdbg_w5 = uvec4(_sdbg_win[20], _sdbg_win[21], _sdbg_win[22], _sdbg_win[23]);
    _sdbg_w6 = uvec4(_sdbg_win[24], _sdbg_win[25], _sdbg_win[26], _sdbg_win[27]);
    _sdbg_w7 = uvec4(_sdbg_win[28], _sdbg_win[29], _sdbg_win[30], _sdbg_win[31]);
#endif
}
