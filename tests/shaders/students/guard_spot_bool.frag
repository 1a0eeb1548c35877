#version 330 core
// a student's spot light: the hard edge a comparison's choice, the soft edge a clamped ramp, one a constant
in vec3 nrmWorld;
in vec3 posWorld;

uniform vec3 lampAt;
uniform vec3 lampAim;
uniform float coneCos;
uniform bool feather;
uniform vec3 lampTint;
uniform vec3 roomLight;
uniform vec3 surface;

out vec4 result;

void main()
{
    const float one = 1.0;
    vec3 n = normalize(nrmWorld);
    vec3 s = normalize(lampAt - posWorld);
    float lit = max(dot(n, s), 0.0);

    vec3 axis = normalize(lampAim - lampAt);
    float along = dot(axis, normalize(posWorld - lampAt));
    float hard = along < coneCos ? 0.0 : one;
    float soft = clamp((along - coneCos) / (one - coneCos), 0.0, one);
    float cone = feather ? soft : hard;

    vec3 rgb = roomLight * surface + cone * lit * lampTint * surface;
    result = vec4(rgb, 1.0);
}
