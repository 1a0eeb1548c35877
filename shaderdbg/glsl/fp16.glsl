// --precision mediump=fp16: a float rounded to half precision as a 16-bit GPU stores it
// (round to nearest even; 11 significant bits; subnormal steps of 2^-24 below 2^-14; beyond
// 65504 +-Inf). Bit operations only, so it runs on GLSL 3.30 (no packHalf2x16). Every name is
// _sdbg_…, so no macro of the user's reaches into it.
float _sdbg_f16(float _sdbg_x) { if (isnan(_sdbg_x) || isinf(_sdbg_x)) return _sdbg_x; float _sdbg_a = abs(_sdbg_x); int _sdbg_e = max(int((floatBitsToUint(_sdbg_a) >> 23) & 0xffu) - 127, -14); float _sdbg_s = uintBitsToFloat(uint(_sdbg_e - 10 + 127) << 23); float _sdbg_r = roundEven(_sdbg_a / _sdbg_s) * _sdbg_s; if (_sdbg_r >= 65520.0) _sdbg_r = uintBitsToFloat(0x7f800000u); return uintBitsToFloat(floatBitsToUint(_sdbg_r) | (floatBitsToUint(_sdbg_x) & 0x80000000u)); }
vec2 _sdbg_f16(vec2 _sdbg_v) { return vec2(_sdbg_f16(_sdbg_v.x), _sdbg_f16(_sdbg_v.y)); }
vec3 _sdbg_f16(vec3 _sdbg_v) { return vec3(_sdbg_f16(_sdbg_v.x), _sdbg_f16(_sdbg_v.y), _sdbg_f16(_sdbg_v.z)); }
vec4 _sdbg_f16(vec4 _sdbg_v) { return vec4(_sdbg_f16(_sdbg_v.x), _sdbg_f16(_sdbg_v.y), _sdbg_f16(_sdbg_v.z), _sdbg_f16(_sdbg_v.w)); }
mat2 _sdbg_f16(mat2 _sdbg_m) { return mat2(_sdbg_f16(_sdbg_m[0]), _sdbg_f16(_sdbg_m[1])); }
mat3 _sdbg_f16(mat3 _sdbg_m) { return mat3(_sdbg_f16(_sdbg_m[0]), _sdbg_f16(_sdbg_m[1]), _sdbg_f16(_sdbg_m[2])); }
mat4 _sdbg_f16(mat4 _sdbg_m) { return mat4(_sdbg_f16(_sdbg_m[0]), _sdbg_f16(_sdbg_m[1]), _sdbg_f16(_sdbg_m[2]), _sdbg_f16(_sdbg_m[3])); }
int _sdbg_f16(int _sdbg_i) { return _sdbg_i; } ivec2 _sdbg_f16(ivec2 _sdbg_i) { return _sdbg_i; } ivec3 _sdbg_f16(ivec3 _sdbg_i) { return _sdbg_i; } ivec4 _sdbg_f16(ivec4 _sdbg_i) { return _sdbg_i; }
uint _sdbg_f16(uint _sdbg_i) { return _sdbg_i; } uvec2 _sdbg_f16(uvec2 _sdbg_i) { return _sdbg_i; } uvec3 _sdbg_f16(uvec3 _sdbg_i) { return _sdbg_i; } uvec4 _sdbg_f16(uvec4 _sdbg_i) { return _sdbg_i; }
bool _sdbg_f16(bool _sdbg_i) { return _sdbg_i; } bvec2 _sdbg_f16(bvec2 _sdbg_i) { return _sdbg_i; } bvec3 _sdbg_f16(bvec3 _sdbg_i) { return _sdbg_i; } bvec4 _sdbg_f16(bvec4 _sdbg_i) { return _sdbg_i; }
