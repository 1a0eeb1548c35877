// Component-wise matrix division by zero and NaN/Inf checks, for the matrix $M ($C columns).
$M _sdbg_hz_den(uint k, $M m) {
    for (int i = 0; i < $C; i++) _sdbg_hz_fire(k, any(equal(_sdbg_v4(m[i]), vec4(0.0))));
    return m;
}
void _sdbg_hz_check(uint k, $M m) {
    for (int i = 0; i < $C; i++) {
        _sdbg_hz_fire(k, _sdbg_nan4(_sdbg_v4(m[i])));
        _sdbg_hz_fire(k + 1u, _sdbg_inf4(_sdbg_v4(m[i])));
    }
}
