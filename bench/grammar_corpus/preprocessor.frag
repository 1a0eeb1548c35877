#version 330 core
// Feature toggles: macros with arguments, #ifdef around functions, #if/#elif.

#define USE_FOG
#define SHADOW_TAPS 4
#define SATURATE(x) clamp((x), 0.0, 1.0)
#define LUMA(c) dot((c), vec3(0.2126, 0.7152, 0.0722))
#define LERP3(a, b, t) \
    mix((a), (b), (t))

#ifndef QUALITY
#define QUALITY 2
#endif

in vec2 vUv;
in float vDepth;
layout(location = 0) out vec4 fragColor;

uniform sampler2D uScene;
uniform vec3 uFogColor;

#ifdef USE_FOG
uniform float uFogDensity;

vec3 applyFog(vec3 color, float depth)
{
    float f = SATURATE(exp(-uFogDensity * depth));
    return LERP3(uFogColor, color, f);
}
#else
vec3 applyFog(vec3 color, float depth)
{
    return color;
}
#endif

#if QUALITY > 1
vec3 sharpen(vec2 uv)
{
    vec2 px = 1.0 / vec2(textureSize(uScene, 0));
    vec3 c = texture(uScene, uv).rgb * 5.0;
    c -= texture(uScene, uv + vec2(px.x, 0.0)).rgb;
    c -= texture(uScene, uv - vec2(px.x, 0.0)).rgb;
    c -= texture(uScene, uv + vec2(0.0, px.y)).rgb;
    c -= texture(uScene, uv - vec2(0.0, px.y)).rgb;
    return c;
}
#elif QUALITY == 1
vec3 sharpen(vec2 uv) { return texture(uScene, uv).rgb; }
#else
#error "unsupported QUALITY"
#endif

#undef LERP3

void main()
{
    vec3 color = sharpen(vUv);
#if defined(USE_FOG) && SHADOW_TAPS >= 4
    color = applyFog(color, vDepth);
#endif
    float l = LUMA(color);
    fragColor = vec4(color, SATURATE(l));
}
