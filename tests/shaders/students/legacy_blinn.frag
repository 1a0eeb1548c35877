#version 120
// Blinn-Phong from light 0 as a point light; the eye's position given by the app
varying vec3 normal;
varying vec3 pos;
uniform vec3 eyePos;

void main()
{
    vec3 N = normalize(normal);
    vec3 L = normalize(gl_LightSource[0].position.xyz - pos);
    vec3 V = normalize(eyePos - pos);
    vec3 H = normalize(L + V);
    float diff = max(dot(N, L), 0.0);
    float spec = max(dot(N, H), 0.0);
    vec3 amb = gl_LightModel.ambient.rgb * gl_FrontMaterial.diffuse.rgb;
    vec3 d = diff * gl_LightSource[0].diffuse.rgb * gl_FrontMaterial.diffuse.rgb;
    float p = diff > 0.0 ? pow(spec, gl_FrontMaterial.shininess) : 0.0;
    vec3 s = p * gl_LightSource[0].specular.rgb * gl_FrontMaterial.specular.rgb;
    gl_FragColor = vec4(amb + d + s, 1.0);
}
