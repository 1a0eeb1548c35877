// Encoding rgba8: the lab's colour. [LO, HI] onto the 0..255 of RGBA8 UNORM targets
// (float_targets.glsl); the target clamps to [0, 1] and rounds to 1/255.
uniform vec2 _sdbg_range;   // (LO, HI)

vec4 _sdbg_map(vec4 v) { return (v - _sdbg_range.x) / (_sdbg_range.y - _sdbg_range.x); }

uint _sdbg_flag(uint bits, uint kind) {
    if (kind == 0u && _sdbg_is_nan(bits)) return _SDBG_NAN_LOST;
    if (kind == 0u && _sdbg_is_inf(bits)) return _SDBG_INF_LOST;
    float v = _sdbg_as_float(bits, kind);
    if (v < _sdbg_range.x) return _SDBG_CLAMPED_LOW;
    if (v > _sdbg_range.y) return _SDBG_CLAMPED_HIGH;
    return 0u;
}
