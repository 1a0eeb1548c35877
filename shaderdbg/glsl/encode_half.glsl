// Encoding half: each component as a 16-bit float in RGBA16F targets (float_targets.glsl).
// The target converts (llvmpipe: toward zero, finite overflow to ±65504).
bool _sdbg_split_integers() { return false; }
vec4 _sdbg_map(vec4 v) { return v; }

uvec4 _sdbg_flags4(uvec4 b, uint kind) {
    vec4 v = _sdbg_float4(b, kind);
    uvec4 nan = kind == 0u ? _sdbg_is_nan4(b) : uvec4(0u);
    uvec4 inf = kind == 0u ? _sdbg_is_inf4(b) : uvec4(0u);
    uvec4 saturated = uvec4(greaterThan(abs(v), vec4(65504.0))) * (uvec4(1u) - inf);
    // nonzero below 2^-14, where a half is subnormal or 0 (a float's own subnormal reads as 0
    // under flush, so nonzero is told from its bits)
    uvec4 nonzero = kind == 0u ? uvec4(notEqual(b & 0x7FFFFFFFu, uvec4(0u))) : uvec4(notEqual(v, vec4(0.0)));
    uvec4 tiny = uvec4(lessThan(abs(v), vec4(6.103515625e-05))) * nonzero;
    return nan * _SDBG_CHECK_NAN + inf * _SDBG_CHECK_INF + saturated * _SDBG_SATURATED + tiny * _SDBG_CHECK_ZERO;
}
