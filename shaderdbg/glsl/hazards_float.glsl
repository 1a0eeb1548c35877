// Hazard wrappers for the genType $T (shaderdbg.hazards writes one copy each for float, vec2,
// vec3 and vec4). Each runs the built-in unchanged and sets the bits of the conditions that held;
// a built-in with two conditions uses k and k + 1.
$T _sdbg_hz_pow(uint k, $T x, $T y) {
    vec4 X = _sdbg_v4(x);
    _sdbg_hz_fire(k, any(lessThan(X, vec4(0.0))));
    _sdbg_hz_fire(k + 1u, _sdbg_both(equal(X, vec4(0.0)), lessThanEqual(_sdbg_v4(y), vec4(0.0))));
    return pow(x, y);
}
$T _sdbg_hz_sqrt(uint k, $T x) { _sdbg_hz_fire(k, any(lessThan(_sdbg_v4(x), vec4(0.0)))); return sqrt(x); }
$T _sdbg_hz_inversesqrt(uint k, $T x) {
    _sdbg_hz_fire(k, any(lessThanEqual(_sdbg_v4(x), vec4(0.0))));
    return inversesqrt(x);
}
$T _sdbg_hz_log(uint k, $T x) { _sdbg_hz_fire(k, any(lessThanEqual(_sdbg_v4(x), vec4(0.0)))); return log(x); }
$T _sdbg_hz_log2(uint k, $T x) { _sdbg_hz_fire(k, any(lessThanEqual(_sdbg_v4(x), vec4(0.0)))); return log2(x); }
$T _sdbg_hz_normalize(uint k, $T x) { _sdbg_hz_fire(k, dot(x, x) == 0.0); return normalize(x); }
$T _sdbg_hz_asin(uint k, $T x) { _sdbg_hz_fire(k, any(greaterThan(abs(_sdbg_v4(x)), vec4(1.0)))); return asin(x); }
$T _sdbg_hz_acos(uint k, $T x) { _sdbg_hz_fire(k, any(greaterThan(abs(_sdbg_v4(x)), vec4(1.0)))); return acos(x); }
$T _sdbg_hz_atan(uint k, $T y, $T x) {
    _sdbg_hz_fire(k, _sdbg_both(equal(_sdbg_v4(x), vec4(0.0)), equal(_sdbg_v4(y), vec4(0.0))));
    return atan(y, x);
}
$T _sdbg_hz_smoothstep(uint k, $T e0, $T e1, $T x) {
    _sdbg_hz_fire(k, any(greaterThanEqual(_sdbg_v4(e0), _sdbg_v4(e1))));
    return smoothstep(e0, e1, x);
}
$T _sdbg_hz_mod(uint k, $T x, $T y) { _sdbg_hz_fire(k, any(equal(_sdbg_v4(y), vec4(0.0)))); return mod(x, y); }
$T _sdbg_hz_den(uint k, $T b) { _sdbg_hz_fire(k, any(equal(_sdbg_v4(b), vec4(0.0)))); return b; }
void _sdbg_hz_check(uint k, $T v) {
    vec4 V = _sdbg_v4(v);
    _sdbg_hz_fire(k, _sdbg_nan4(V));
    _sdbg_hz_fire(k + 1u, _sdbg_inf4(V));
}
