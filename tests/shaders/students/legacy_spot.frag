#version 120
// A spot light from light 0: GL's spot direction and the cosine of its cut-off angle
varying vec3 n;
varying vec3 p;
uniform bool soft;

void main()
{
    vec3 N = normalize(n);
    vec3 L = normalize(gl_LightSource[0].position.xyz - p);
    float nl = max(dot(N, L), 0.0);
    vec3 axis = normalize(gl_LightSource[0].spotDirection);
    vec3 D = normalize(p - gl_LightSource[0].position.xyz);
    float c = dot(axis, D);
    float cosCut = gl_LightSource[0].spotCosCutoff;
    float hard = c < cosCut ? 0.0 : 1.0;
    float ramp = clamp((c - cosCut) / (1.0 - cosCut), 0.0, 1.0);
    float f = soft ? ramp : hard;
    vec3 amb = gl_LightModel.ambient.rgb * gl_FrontMaterial.diffuse.rgb;
    vec3 dif = f * nl * gl_LightSource[0].diffuse.rgb * gl_FrontMaterial.diffuse.rgb;
    gl_FragColor = vec4(amb + dif, 1.0);
}
