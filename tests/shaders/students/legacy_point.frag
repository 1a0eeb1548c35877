#version 120
// A point light with GL's attenuation 1 / (k_c + k_l d + k_q d²), from light 0
varying vec3 n;
varying vec3 p;

void main()
{
    vec3 N = normalize(n);
    vec3 toLight = gl_LightSource[0].position.xyz - p;
    float d = length(toLight);
    vec3 L = toLight / d;
    float att = 1.0 / (gl_LightSource[0].constantAttenuation + gl_LightSource[0].linearAttenuation * d
                       + gl_LightSource[0].quadraticAttenuation * d * d);
    float nl = max(dot(N, L), 0.0);
    vec3 amb = gl_LightModel.ambient.rgb * gl_FrontMaterial.diffuse.rgb;
    vec3 dif = att * nl * gl_LightSource[0].diffuse.rgb * gl_FrontMaterial.diffuse.rgb;
    gl_FragColor = vec4(amb + dif, 1.0);
}
