// Encoding half: each component as a 16-bit float in RGBA16F targets (float_targets.glsl).
// The target converts (llvmpipe: toward zero, finite overflow to ±65504).
vec4 _sdbg_map(vec4 v) { return v; }

uint _sdbg_flag(uint bits, uint kind) {
    if (kind == 0u && _sdbg_is_nan(bits)) return _SDBG_CHECK_NAN;
    if (kind == 0u && _sdbg_is_inf(bits)) return _SDBG_CHECK_INF;
    float v = _sdbg_as_float(bits, kind);
    if (abs(v) > 65504.0) return _SDBG_SATURATED;
    // below 2^-14 a half is subnormal, below 2^-24 it is 0: a target may flush either
    if (v != 0.0 && abs(v) < 6.103515625e-05) return _SDBG_CHECK_ZERO;
    if (kind == 0u && _sdbg_is_subnormal(bits)) return _SDBG_CHECK_ZERO;
    return 0u;
}
