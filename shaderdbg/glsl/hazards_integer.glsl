// Integer division by zero, for the genIType/genUType $T (compared as $V).
$T _sdbg_hz_den(uint k, $T b) { _sdbg_hz_fire(k, any(equal(_sdbg_v4(b), $V(0)))); return b; }
