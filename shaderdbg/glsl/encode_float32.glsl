// Encoding float32: each component as a 32-bit float in RGBA32F targets (float_targets.glsl).
// Floats are written as they are, bools as 0 or 1; ints and uints split into two exact
// 16-bit halves (float_targets.glsl), so every integer comes back exact.
vec4 _sdbg_map(vec4 v) { return v; }
bool _sdbg_split_integers() { return true; }

// A float the target may lose is a question (flushed? dropped?); integers and bools are exact.
uvec4 _sdbg_flags4(uvec4 b, uint kind) {
    if (kind == 0u)
        return _sdbg_is_nan4(b) * _SDBG_CHECK_NAN + _sdbg_is_inf4(b) * _SDBG_CHECK_INF
             + _sdbg_is_subnormal4(b) * _SDBG_CHECK_ZERO;
    return uvec4(0u);
}
