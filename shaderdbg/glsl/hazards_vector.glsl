// Hazard wrappers of the built-ins' scalar-argument forms for the vector $T (vec2, vec3, vec4).
$T _sdbg_hz_smoothstep(uint k, float e0, float e1, $T x) {
    _sdbg_hz_fire(k, e0 >= e1);
    return smoothstep(e0, e1, x);
}
$T _sdbg_hz_mod(uint k, $T x, float y) { _sdbg_hz_fire(k, y == 0.0); return mod(x, y); }
