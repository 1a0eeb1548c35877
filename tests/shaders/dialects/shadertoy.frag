// A Shadertoy Image pass as pasted from the site: no #version, no main.
#define SPEED 2.0
float pulse(float t) { return 0.5 + 0.5 * sin(SPEED * t); }

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = fragCoord / iResolution.xy;
    float w = pulse(iTime);
    vec3 texel = texture(iChannel0, uv).rgb;
    vec2 mouse = iMouse.xy / iResolution.xy;
    float frame = float(iFrame);
    fragColor = vec4(texel * w, 1.0);
}
