#version 330 core
// Each hazardous call fires on its own part of the frame: t is swept across x and
// s across y (pixel centres, never exactly 0), so where each fires is known in numpy.
in float t;
in float s;
out vec4 frag_color;

void main() {
    float a = pow(s, 2.0);                          // @pow-negative
    float b = pow(max(t, 0.0), s);                  // @pow-zero
    float c = sqrt(t - 0.5);                        // @sqrt
    float d = inversesqrt(t) + log(t + 0.5);        // @inversesqrt-log
    float e = log2(s + 0.5);                        // @log2
    vec2 n = normalize(vec2(max(t, 0.0), 0.0));     // @normalize
    float f = 1.0 / max(s, 0.0);                    // @division
    float g = asin(2.0 * t) + acos(2.0 * s);        // @asin-acos
    float h = atan(max(s, 0.0), max(t, 0.0));       // @atan
    float k = smoothstep(s, 0.0, t);                // @smoothstep
    float m = mod(t, max(s, 0.0));                  // @mod
    int i = int(floor(t * 2.0));
    int j = 7 / i;                                  // @int-division
    const float third = 1.0 / 3.0;                  // a constant expression: left alone
    frag_color = vec4(a + b + c + d, e + f + g + h, k + m + float(j), n.x * third);
}
